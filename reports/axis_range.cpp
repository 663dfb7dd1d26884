#include "reports/internal/axis_range.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace lblcheck::reports {

void RangeAccumulator::add(double v) {
  if (!std::isfinite(v)) return;
  if (!any_) {
    lo_ = hi_ = v;
    any_ = true;
  } else {
    lo_ = std::min(lo_, v);
    hi_ = std::max(hi_, v);
  }
}

void RangeAccumulator::add(std::span<const double> values) {
  for (const double v : values) add(v);
}

std::optional<AxisRange> RangeAccumulator::range() const {
  if (!any_) return std::nullopt;
  return AxisRange{lo_, hi_};
}

AxisRange resolve_range(std::optional<AxisRange> data, std::optional<double> lo,
                        std::optional<double> hi, double margin, const std::string& what) {
  if ((lo && !std::isfinite(*lo)) || (hi && !std::isfinite(*hi)))
    throw InputError(what, "axis limit is not a finite number");
  if (lo && hi) {
    if (!(*lo < *hi)) throw InputError(what, "axis minimum must be below the maximum");
    return {*lo, *hi};
  }
  AxisRange r = data.value_or(AxisRange{0.0, 1.0});
  // A span lost in rounding (1e-13 m at a 500 km offset) counts as flat.
  if (r.span() > 1e-9 * std::max(std::abs(r.lo), std::abs(r.hi))) {
    const double pad = margin * r.span();
    r = {r.lo - pad, r.hi + pad};
  } else {
    // Flat data: centre it in a range scaled to its magnitude.
    const double half = std::max(0.5, std::abs(r.lo) * 0.05);
    r = {r.lo - half, r.hi + half};
  }
  if (lo) r.lo = *lo;
  if (hi) r.hi = *hi;
  if (!(r.lo < r.hi)) {
    // One explicit bound beyond all the data: keep the bound, give the
    // other side a unit-sized extent.
    const double extent = std::max(1.0, std::abs(lo ? *lo : *hi) * 0.1);
    if (lo)
      r.hi = r.lo + extent;
    else
      r.lo = r.hi - extent;
  }
  // Values near the double range could overflow the padding.
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) throw InputError(what, "data range too large");
  return r;
}

}  // namespace lblcheck::reports
