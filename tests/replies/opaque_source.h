// A reply source with its closed form hidden: only replies() is passed on,
// so code that would take a shortcut for the exact source must take the
// general path (the iterated solve) instead.
#pragma once

#include <string>
#include <vector>

#include "replies/reply_source.h"

namespace lblcheck::test_support {

class Opaque final : public ReplySource {
 public:
  explicit Opaque(const ReplySource& inner) : inner_(inner) {}
  size_t beacon_count() const override { return inner_.beacon_count(); }
  std::vector<BeaconReply> replies(const Vec3& p) const override { return inner_.replies(p); }
  std::string describe() const override { return "opaque " + inner_.describe(); }

 private:
  const ReplySource& inner_;
};

}  // namespace lblcheck::test_support
