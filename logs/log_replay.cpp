#include "logs/log_replay.h"

#include <cmath>

#include "core/option_problem.h"
#include "scenarios/lbl_config.h"
#include "sweep/create_failure.h"

namespace lblcheck::logs {
namespace {

double rms_m(const OracleFix& fix) {
  return fix.replies_used > 0 ? std::sqrt(fix.cost_m2 / fix.replies_used) : 0.0;
}

Ping to_ping(const LoggedPing& logged) {
  Ping ping;
  ping.t_s = logged.t_s;
  ping.twtt_s = logged.twtt_s;
  ping.depth_m = logged.depth_m;
  return ping;
}

}  // namespace

std::optional<Vec3> fix_position(const FixOutcome& outcome) {
  if (outcome.kind != FixKind::kOk || !outcome.has_position()) {
    return std::nullopt;
  }
  return outcome.pos_end_m;
}

std::string LogReplayOptions::validate() const {
  if (std::string why = tolerance.validate(); !why.empty()) {
    return why;
  }
  if (!std::isfinite(outlier_floor_m) || outlier_floor_m <= 0.0) {
    return "outlier_floor_m: must be a finite distance > 0 m";
  }
  return "";
}

double LogReplayOptions::outlier_rms_m(double sound_speed_mps) const {
  return std::max(outlier_floor_m, 3.0 * sound_speed_mps * tolerance.noise_sigma_s);
}

ScreenedOracle solve_screened(const LblConfig& config, const Ping& ping,
                              const OracleOptions& options, double consistent_rms_m) {
  ScreenedOracle out;
  out.fix = solve_fix(config, ping, options);
  out.rms_all_m = rms_m(out.fix);
  if (!out.fix.usable || out.fix.dof < 1 || out.rms_all_m <= consistent_rms_m) {
    return out;
  }
  // Leave each reply out in turn; the outlier is identified only when
  // exactly one subset agrees, and that subset still has a redundant reply
  // (with none, any subset fits exactly and proves nothing).
  std::optional<std::size_t> found;
  OracleFix found_fix;
  int agreeing = 0;
  for (std::size_t b = 0; b < ping.twtt_s.size(); ++b) {
    if (!Ping::is_reply(ping.twtt_s[b])) {
      continue;
    }
    Ping without = ping;
    without.twtt_s[b] = std::nan("");
    OracleFix fix = solve_fix(config, without, options);
    if (fix.usable && fix.dof >= 1 && rms_m(fix) <= consistent_rms_m) {
      ++agreeing;
      found = b;
      found_fix = std::move(fix);
    }
  }
  if (agreeing == 1) {
    out.outlier_beacon = found;
    out.fix = std::move(found_fix);
  } else {
    out.inconsistent = true;
  }
  return out;
}

int LogReplayResult::estimator_failures() const {
  int n = 0;
  for (const ReplayedLogPing& p : pings) {
    n += p.estimator_failure;
  }
  return n;
}

LogReplayResult replay_log(const PingLog& log, const Scenario& scenario,
                           const EstimatorUnderTest& estimator, const LogReplayOptions& options,
                           const std::atomic<bool>* stop) {
  require_no_problem(options.validate());
  const LblConfig config = make_lbl_config(scenario);
  LogReplayResult result;
  std::vector<std::unique_ptr<EstimatorClient>> clients;
  clients.push_back(estimator.open());
  EstimatorClient& client = *clients.front();
  const EstimatorUnderTest without_options = estimator.without_options();
  sweep::ClientFactory open_without_options;
  if (!estimator.options.options.empty()) {
    open_without_options = [&] { return without_options.open(); };
  }
  if (const auto failure = sweep::configure_workers(clients, config, open_without_options)) {
    result.estimator = estimator.spec;
    result.create_failure =
        std::string(sweep::to_string(failure->verdict)) + ": " + failure->reason;
    return result;
  }
  result.estimator = client.describe();
  result.estimator_identity = client.identity();
  const OracleOptions oracle_options = sweep::oracle_options_for(options.tolerance);
  const double consistent_rms_m = options.outlier_rms_m(config.sound_speed_mps);
  for (std::size_t i = 0; i < log.pings.size(); ++i) {
    if (stop != nullptr && stop->load()) {
      result.complete = false;
      break;
    }
    const Ping ping = to_ping(log.pings[i]);
    ReplayedLogPing out;
    out.log_index = i;
    out.estimate = client.fix(ping);
    out.oracle = solve_screened(config, ping, oracle_options, consistent_rms_m);
    // Judged against the oracle's fix (see the header); where the oracle
    // has none, the estimate is its own reference, so only its kind counts.
    const OracleFix& oracle = out.oracle.fix;
    const Vec3 reference =
        oracle.usable ? oracle.pos_end_m : fix_position(out.estimate).value_or(Vec3::Zero());
    // A rejected reply counts as a signal fault, so disagreeing with the
    // screened oracle there is put down to the signal, not the estimator.
    std::vector<double> twtt_s = ping.twtt_s;
    if (out.oracle.outlier_beacon) {
      twtt_s[*out.oracle.outlier_beacon] = std::nan("");
    }
    out.judgement =
        sweep::judge(reference, out.estimate, oracle, twtt_s, {}, options.tolerance, std::nullopt);
    out.estimator_failure = out.judgement.verdict != sweep::Verdict::kPass &&
                            out.judgement.attribution == sweep::Attribution::kEstimatorDefect;
    result.pings.push_back(std::move(out));
    if (result.pings.back().estimate.kind == FixKind::kCrash) {
      // The estimator is gone; the rest of the log would only repeat it.
      result.complete = false;
      break;
    }
  }
  return result;
}

}  // namespace lblcheck::logs
