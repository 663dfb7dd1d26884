// Output files are written atomically: to a temporary file beside the target,
// flushed, then renamed over it, so a reader never sees half a file and an
// interrupted run never leaves a truncated result.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace lblcheck {

// Writes `content` to `path` atomically. Throws InputError naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// A stream that becomes `path` only when commit() is called; destroyed
// without commit, the temporary file is removed and `path` is untouched.
class AtomicOfstream {
 public:
  explicit AtomicOfstream(std::filesystem::path path);
  ~AtomicOfstream();
  AtomicOfstream(const AtomicOfstream&) = delete;
  AtomicOfstream& operator=(const AtomicOfstream&) = delete;

  std::ofstream& stream() { return out_; }
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Creates `dir` (and parents) or throws InputError naming it.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace lblcheck
