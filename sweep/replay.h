// Replaying recorded pings (a reproducer, a fuzz corpus entry): each ping
// goes to the estimator and to the oracle and is judged exactly as a sweep
// judges a cell. A ping without a recorded truth is judged against the
// oracle's fix.
#pragma once

#include <optional>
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

// Stimuli to replay the pings with, in place of what was recorded: a
// dead-reckoning prior at each ping's recorded truth plus an offset, and a
// time added to every ping (the same pings after long uptimes).
struct ReplayStimuli {
  std::optional<Vec3> prior_offset_m;
  double time_shift_s = 0.0;
};

// `client` must be configured for the scenario's beacons already (see
// make_lbl_config). Throws InputError when the scenario has no
// pings or a ping's reply count does not match the beacons, or when a prior
// offset is asked for a ping without a recorded truth.
ReplayResult replay_pings(const Scenario& scenario, EstimatorClient& client,
                          const ToleranceOptions& tolerance, const ReplayStimuli& stimuli = {});

}  // namespace lblcheck::sweep
