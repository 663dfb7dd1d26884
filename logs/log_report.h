// The replay-log report folder (docs/log-format.md): results.csv (one row
// per ping), summary.json (fix rate, oracle residuals per beacon, estimator
// minus oracle, error against the truth, outlier pings, gaps),
// trajectory.png, error.png, error_cdf.png and junit.xml, each written atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error_stats.h"
#include "logs/log_replay.h"
#include "logs/ping_log.h"

namespace lblcheck::logs {

struct LogStats {
  int pings = 0;
  int estimator_fixes = 0, oracle_fixes = 0;
  double fix_rate = 0.0;  // the estimator's, of the pings replayed
  int estimator_failures = 0;
  int outlier_pings = 0;
  HorizontalErrorStats estimator_minus_oracle;
  std::optional<HorizontalErrorStats> estimator_vs_truth, oracle_vs_truth;
};
LogStats log_stats(const PingLog& log, const LogReplayResult& result);

nlohmann::json log_summary_json(const PingLog& log, const Scenario& scenario,
                                const LogReplayResult& result, const LogReplayOptions& options);

// Writes the whole folder (creating it). Throws InputError when it cannot.
void write_log_report(const PingLog& log, const Scenario& scenario, const LogReplayResult& result,
                      const LogReplayOptions& options, const std::filesystem::path& dir);

// The trajectories in the TUM format evo reads: DIR/estimate.tum (each
// estimator fix), DIR/oracle.tum (each usable oracle fix) and, when the log
// has a truth, DIR/truth.tum; e.g. `evo_ape tum DIR/truth.tum DIR/estimate.tum`.
void write_log_tum(const PingLog& log, const LogReplayResult& result,
                   const std::filesystem::path& dir);

}  // namespace lblcheck::logs
