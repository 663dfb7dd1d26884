#include "core/clock_model.h"

#include <cmath>

#include "core/number_text.h"

namespace lblcheck {

std::string ClockError::problem() const {
  if (!std::isfinite(offset_s) || std::abs(offset_s) > kMaxClockOffsetS)
    return "offset_s " + format_g9(offset_s) + " must be a finite number of at most " +
           format_g9(kMaxClockOffsetS) + " s either way";
  if (!std::isfinite(drift_ppm) || std::abs(drift_ppm) > kMaxClockDriftPpm)
    return "drift_ppm " + format_g9(drift_ppm) + " must be a finite number of at most " +
           format_g9(kMaxClockDriftPpm) + " ppm either way";
  if (!std::isfinite(synchronised_at_s))
    return "synchronised_at_s " + format_g9(synchronised_at_s) + " must be a finite time";
  return {};
}

}  // namespace lblcheck
