// The general Gaussian-ray-tracing path, which uses no symmetry: every ray of
// the 3-D fan is traced on its own and checked against every image of every
// receiver, and q is taken from the ray's own miss, the angle that the miss
// distance subtends at the source, q = atan(d / s). No eigen-ray is looked
// for, so this is the form that extends to environments without the fan
// interpolation's assumptions; it is slow (tens of thousands of traces per
// source) and serves to verify GrtModel, which must agree with it.
#pragma once

#include <cstddef>
#include <vector>

#include "acoustics/grt_options.h"
#include "core/geometry.h"
#include "core/waveguide.h"
#include "acoustics/arrival.h"

namespace lblcheck {

struct GeneralGrtResult {
  std::vector<Arrivals> contributions;  // per receiver, sorted by time
  size_t rays_traced = 0;
};

// Throws InputError as GrtModel does. Identical results for any thread count.
GeneralGrtResult grt_contributions_general(const Waveguide& water, const Vec3& source_end_m,
                                           const std::vector<Vec3>& receivers_end_m,
                                           const GrtOptions& options, int threads);

}  // namespace lblcheck
