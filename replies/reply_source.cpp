#include "replies/reply_source.h"

namespace lblcheck {

std::string BeaconReply::label() const {
  if (!replied) return "none";
  if (bounces == 0) return "direct";
  return "bounce:" + std::to_string(bounces);
}

}  // namespace lblcheck
