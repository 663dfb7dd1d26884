#include "sweep/replay.h"

#include "core/errors.h"
#include "core/option_problem.h"
#include "oracle/multilateration.h"
#include "scenarios/lbl_config.h"
#include "sweep/cell_ping.h"

namespace lblcheck::sweep {

int ReplayResult::failing() const {
  int n = 0;
  for (const auto& p : pings) n += p.judgement.verdict != Verdict::kPass;
  return n;
}

ReplayResult replay_pings(const Scenario& scenario, EstimatorClient& client,
                          const ToleranceOptions& tolerance, const ReplayStimuli& stimuli) {
  require_no_problem(tolerance.validate());
  if (scenario.pings.empty()) {
    throw InputError(scenario.source, "pings", "no pings to replay (a reproducer holds `pings:`)");
  }
  const LblConfig config = make_lbl_config(scenario);
  const OracleOptions oracle_options = oracle_options_for(tolerance);
  ReplayResult result;
  for (size_t i = 0; i < scenario.pings.size(); ++i) {
    const PingRecord& rec = scenario.pings[i];
    if (rec.twtt_s.size() != scenario.beacons.size()) {
      throw InputError(scenario.source, "pings[" + std::to_string(i) + "].twtt_s",
                       "has " + std::to_string(rec.twtt_s.size()) + " reply times for " +
                           std::to_string(scenario.beacons.size()) + " beacons");
    }
    Ping ping = to_ping(rec);
    ping.t_s += stimuli.time_shift_s;
    if (stimuli.prior_offset_m) {
      if (!rec.true_pos_end_m) {
        throw InputError(scenario.source, "pings[" + std::to_string(i) + "].true_m",
                         "a prior offset needs the ping's recorded truth");
      }
      ping.prior_pos_end_m = *rec.true_pos_end_m + *stimuli.prior_offset_m;
    }
    client.reset();  // as in a sweep: each recorded ping is a fresh start
    ReplayedPing out;
    out.outcome = client.fix(ping);
    out.note = rec.note;
    const OracleFix oracle = solve_fix(config, ping, oracle_options);
    out.truth_recorded = rec.true_pos_end_m.has_value();
    Vec3 truth = rec.true_pos_end_m.value_or(oracle.usable ? oracle.pos_end_m
                                                           : position_or_nan(out.outcome));
    if (!truth.allFinite()) truth = Vec3::Zero();
    out.judgement =
        judge(truth, out.outcome, oracle, ping.twtt_s, {}, tolerance, ping.prior_pos_end_m);
    result.pings.push_back(std::move(out));
  }
  return result;
}

}  // namespace lblcheck::sweep
