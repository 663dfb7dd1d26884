// Writing an lblcheck_fix: the small helpers every estimator here uses so
// that a declined fix never carries a stale position and a reason always fits
// the caller's buffer.
#pragma once

#include <string_view>

#include "core/geometry.h"
#include "lblcheck/estimator_abi.h"

namespace lblcheck::estimators {

// No position, status ERROR, empty reason, no flags, used beacons not
// reported; keeps out.struct_size.
void clear_fix(lblcheck_fix& out);

// Marks the fix declined with `status` and `reason` (truncated to fit). Returns status.
int32_t decline(lblcheck_fix& out, lblcheck_status status, std::string_view reason);

// A valid fix at pos_end_m; `reason` may note something (an outlier rejected).
void accept(lblcheck_fix& out, const Vec3& pos_end_m, std::string_view reason = {});

// Raises LBLCHECK_FLAG_* bits on the fix (they add up).
void raise_flags(lblcheck_fix& out, uint32_t flags);

// Reports which replies the fix used: bit b for config beacon b.
void set_used_beacons(lblcheck_fix& out, uint32_t used_beacons);

// Replaces the reason (truncated to fit), keeping status and position.
void set_reason(lblcheck_fix& out, std::string_view reason);

}  // namespace lblcheck::estimators
