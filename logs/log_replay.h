// Replaying a recorded log: every ping goes, in order and without a reset
// (a log is one vehicle's sequence), to the estimator under test and to the
// oracle; the oracle screens the replies for one outlier; each ping is
// judged as a sweep judges a cell, against the oracle's fix (a sea log's
// truth, GNSS or a post-processed track, is too coarse to judge a solver
// by: the error against it is reported, not judged).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "logs/ping_log.h"
#include "oracle/multilateration.h"
#include "scenarios/scenario.h"
#include "sweep/verdict.h"
#include "transport/estimator_under_test.h"

namespace lblcheck::logs {

struct LogReplayOptions {
  // noise_sigma_s: the log's one-way timing noise (s, 1 sigma); it widens
  // the tolerance and sets the oracle's outlier threshold. A sea log is
  // never exact: the default is a typical 0.1 ms.
  sweep::ToleranceOptions tolerance{.floor_m = 0.01, .k_sigma = 5.0, .noise_sigma_s = 1e-4};
  // Replies consistent when the oracle's residual RMS is at most
  // max(outlier_floor_m, 3 x sound speed x noise_sigma_s).
  double outlier_floor_m = 0.25;
  std::string validate() const;  // empty when usable
  double outlier_rms_m(double sound_speed_mps) const;
};

// The oracle's fix of one ping, with at most one reply left out: where the
// replies disagree (residual RMS over the threshold) and leaving out exactly
// one beacon makes the rest agree, that beacon is rejected as an outlier.
struct ScreenedOracle {
  OracleFix fix;
  std::optional<std::size_t> outlier_beacon;  // rejected reply (scenario index)
  double rms_all_m = 0.0;                     // residual RMS with every reply
  bool inconsistent = false;  // the replies disagree and no single outlier explains it
};
ScreenedOracle solve_screened(const LblConfig& config, const Ping& ping,
                              const OracleOptions& options, double consistent_rms_m);

// The estimator's position when it made a fix (kind OK and a finite position).
std::optional<Vec3> fix_position(const FixOutcome& outcome);

struct ReplayedLogPing {
  std::size_t log_index = 0;  // into PingLog::pings
  FixOutcome estimate;
  ScreenedOracle oracle;
  sweep::Judgement judgement;
  // A failure that is the estimator's: not PASS, attributed ESTIMATOR_DEFECT.
  bool estimator_failure = false;
};

struct LogReplayResult {
  std::string estimator;                      // the client's describe()
  EstimatorIdentity estimator_identity;       // its name and version
  std::optional<std::string> create_failure;  // create() crashed, hung or refused: no pings run
  std::vector<ReplayedLogPing> pings;
  bool complete = true;  // false: interrupted (the pings so far are kept)
  int estimator_failures() const;
};

// Opens the estimator, configures it for the scenario (a create() failure is
// recorded, not thrown; a refused option is InputError) and replays every
// ping. Stops early, keeping what it has, when `stop` is set.
LogReplayResult replay_log(const PingLog& log, const Scenario& scenario,
                           const EstimatorUnderTest& estimator, const LogReplayOptions& options,
                           const std::atomic<bool>* stop = nullptr);

}  // namespace lblcheck::logs
