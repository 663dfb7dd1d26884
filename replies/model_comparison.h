// The paper's evaluation of the ray tracer (Figure 6): for every receiver
// and every beacon (reciprocity: the beacon is the source), the standard
// deviation of the GRT signal minus the image-method signal over the signal
// window, absolute and relative to the RMS of the image-method signal.
#pragma once

#include <vector>

#include "acoustics/arrival.h"
#include "acoustics/grt_options.h"
#include "core/geometry.h"
#include "core/waveguide.h"

namespace lblcheck {

struct SignalDifference {
  double std = 0.0;            // population std of (model - reference) samples
  double rms_reference = 0.0;  // RMS of the reference samples
  double std_rel() const { return rms_reference > 0.0 ? std / rms_reference : 0.0; }
  size_t samples = 0;
};

// Both signals sampled at tone.sample_rate_hz over the signal window: from
// the earliest arrival of either list to the end of the latest burst.
SignalDifference signal_difference(const Arrivals& model, const Arrivals& reference,
                                   const ToneBurst& tone);

struct ModelStdRow {
  int receiver = 0;  // 1-based, in the order given (the grid's column-wise numbering)
  int beacon = 0;    // 1-based
  double x_m = 0.0, y_m = 0.0;
  double range_m = 0.0;  // beacon to receiver (3-D)
  double std = 0.0, std_rel = 0.0;
};

struct ModelComparisonSetup {
  Waveguide water;
  ToneBurst tone;
  std::vector<Beacon> beacons;
  std::vector<Vec3> receivers_end_m;
  GrtOptions grt;
  int threads = 0;  // <= 0: all hardware threads
};

// Rows receiver-major (receiver 1 with beacons 1..B, then receiver 2, ...).
// Throws InputError for a depth-dependent profile (no image method there),
// bad options, or a receiver on a beacon.
std::vector<ModelStdRow> compare_models(const ModelComparisonSetup& setup);

}  // namespace lblcheck
