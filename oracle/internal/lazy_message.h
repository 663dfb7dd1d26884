// A message stream built on first use (internal). The oracle checks its
// input and options on every fix, and constructing a std::ostringstream (its
// locale) costs more than the checks, which almost always pass.
#pragma once

#include <optional>
#include <sstream>
#include <string>

namespace lblcheck::mlat {

class LazyMessage {
 public:
  template <class T>
  LazyMessage& operator<<(const T& value) {
    if (!stream_) stream_.emplace();
    *stream_ << value;
    return *this;
  }
  std::string str() const { return stream_ ? stream_->str() : std::string(); }

 private:
  std::optional<std::ostringstream> stream_;
};

}  // namespace lblcheck::mlat
