#include "estimators/internal/fix_result.h"

#include <cstring>
#include <limits>

namespace lblcheck::estimators {

void clear_fix(lblcheck_fix& out) {
  const uint32_t size = out.struct_size;
  std::memset(&out, 0, sizeof(out));
  out.struct_size = size;
  out.status = LBLCHECK_ERROR;
  out.x_m = out.y_m = out.z_m = std::numeric_limits<double>::quiet_NaN();
}

void raise_flags(lblcheck_fix& out, uint32_t flags) {
  out.flags |= flags;
}

void set_used_beacons(lblcheck_fix& out, uint32_t used_beacons) {
  out.used_beacons = used_beacons;
}

void set_reason(lblcheck_fix& out, std::string_view reason) {
  const size_t n =
      reason.size() < LBLCHECK_REASON_LEN - 1 ? reason.size() : LBLCHECK_REASON_LEN - 1;
  if (n > 0) std::memcpy(out.reason, reason.data(), n);  // data() may be null when empty
  out.reason[n] = '\0';
}

int32_t decline(lblcheck_fix& out, lblcheck_status status, std::string_view reason) {
  out.status = status;
  out.valid = 0;
  out.has_covariance = 0;
  // A declined fix says nothing about replies or quality (the host ignores it anyway).
  out.flags = 0;
  out.used_beacons = 0;
  out.x_m = out.y_m = out.z_m = std::numeric_limits<double>::quiet_NaN();
  set_reason(out, reason);
  return status;
}

void accept(lblcheck_fix& out, const Vec3& pos_end_m, std::string_view reason) {
  out.status = LBLCHECK_OK;
  out.valid = 1;
  out.x_m = pos_end_m.x();
  out.y_m = pos_end_m.y();
  out.z_m = pos_end_m.z();
  set_reason(out, reason);
}

}  // namespace lblcheck::estimators
