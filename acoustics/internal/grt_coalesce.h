// Merging of GRT contributions that arrive together. A bundle of fan rays
// around an eigen-ray arrives over a spread of delays of micro-seconds at
// most (exactly one delay in isovelocity water); synthesising each ray
// separately would cost hundreds of tone evaluations per eigen-ray per
// sample. Contributions with the same bounce counts whose delays lie within
// `tolerance_s` of the first of their cluster are replaced by one arrival
// at the amplitude-weighted mean delay with the summed amplitude: the first
// moment is kept, so the signal changes only at second order, by at most
// (2 pi f tolerance)^2 / 2 times the cluster's summed |amplitude|.
#pragma once

#include "acoustics/arrival.h"

namespace lblcheck {

// Result sorted by time (ties: fewer bounces first). tolerance_s >= 0.
Arrivals coalesce_arrivals(Arrivals contributions, double tolerance_s);

}  // namespace lblcheck
