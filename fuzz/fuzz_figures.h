// The fuzz report's figures: where the failures are (failing cases and
// distinct signatures per property) and whether the campaign has saturated
// (distinct signatures found against cases run: a curve still climbing at
// the end says a longer run would find more). Both depend on the cases
// alone, never on timing, so one seed always draws the same figures.
#pragma once

#include <filesystem>

#include "fuzz/fuzz_runner.h"
#include "reports/plot.h"

namespace lblcheck::fuzz {

reports::LinePlot failures_per_property_plot(const FuzzOptions& options, const FuzzReport& report);
reports::LinePlot signatures_over_cases_plot(const FuzzReport& report);

}  // namespace lblcheck::fuzz
