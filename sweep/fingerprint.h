// A sweep's identity for --resume: a hash of everything that determines its
// cells, so a log is never resumed by a sweep that would compute other cells.
#pragma once

#include <string>

#include "scenarios/scenario.h"
#include "sweep/sweep_options.h"

namespace lblcheck::sweep {

std::string sweep_fingerprint(const Scenario& scenario, const SweepOptions& options,
                              const std::string& estimator_identity);

}  // namespace lblcheck::sweep
