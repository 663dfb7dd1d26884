// Replaying recorded pings (a reproducer, a fuzz corpus entry): each ping
// goes to the estimator and to the oracle and is judged exactly as a sweep
// judges a cell. A ping without a recorded truth is judged against the
// oracle's fix.
#pragma once

#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "sweep/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {

struct ReplayedPing {
  FixOutcome outcome;
  Judgement judgement;
  bool truth_recorded = false;
  std::string note;
};

struct ReplayResult {
  std::vector<ReplayedPing> pings;
  int failing() const;
};

// `client` must be configured for the scenario's beacons already (see
// make_lbl_config). Throws InputError when the scenario has no
// pings or a ping's reply count does not match the beacons.
ReplayResult replay_pings(const Scenario& scenario, EstimatorClient& client,
                          const ToleranceOptions& tolerance);

}  // namespace lblcheck::sweep
