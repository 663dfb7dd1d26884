// `lblcheck replay FILE`: replays the pings of a scenario file (a sweep's or
// a fuzz run's reproducer) against an estimator, judging each with the
// oracle exactly as the sweep did. Exit 1 while any ping still fails, 0 once
// the estimator is fixed.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/tolerance_options.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "core/parse_values.h"
#include "fuzz/fuzz_runner.h"
#include "fuzz/reproducer.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sweep/create_failure.h"
#include "sweep/replay.h"
#include "transport/estimator_client.h"

namespace lblcheck::cli {
namespace {

struct ReplayCliOptions {
  std::string file;
  EstimatorFlags estimator;
  uint64_t seed = 1;
  sweep::ToleranceOptions tolerance;
  std::string prior_offset;  // DX,DY[,DZ] (m)
  double time_shift_s = 0.0;
};

std::string number(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void run(const ReplayCliOptions& o) {
  const Scenario scenario = load_scenario(o.file);
  const EstimatorUnderTest estimator = resolve_estimator(o.estimator, scenario.estimator, o.seed);
  const std::string& spec = estimator.spec;
  std::vector<std::unique_ptr<EstimatorClient>> clients;
  clients.push_back(estimator.open());
  EstimatorClient* client = clients.front().get();
  // A fuzz reproducer is re-checked by its property, as `fuzz --replay`
  // does, so that the two commands it suggests always agree (a sequence or a
  // noisy ping is judged as the property judged it, not as a sweep cell).
  if (fuzz::is_fuzz_reproducer(o.file)) {
    const fuzz::ReplayOutcome r = fuzz::replay_reproducer(o.file, *client, {});
    const bool failing = r.result.status == fuzz::CaseStatus::kFail;
    std::cout << "replay: fuzz property " << fuzz::to_string(r.property)
              << (failing ? " still FAILS (" + r.signature + "): " + r.result.detail
                          : std::string(" now holds"))
              << " with " << spec << "\n";
    set_exit_code(failing ? kExitFailures : kExitOk);
    return;
  }
  // As in the sweep: a create() that crashes, hangs or refuses the layout
  // fails every ping (exit 1); only a refused option is bad input.
  const EstimatorUnderTest without_options = estimator.without_options();
  sweep::ClientFactory open_without_options;
  if (!estimator.options.options.empty())
    open_without_options = [&] { return without_options.open(); };
  if (const auto failure =
          sweep::configure_workers(clients, make_lbl_config(scenario), open_without_options)) {
    std::cout << "replay: every ping fails: " << to_string(failure->verdict)
              << " (ESTIMATOR_DEFECT): " << failure->reason << "\n";
    set_exit_code(kExitFailures);
    return;
  }
  sweep::ReplayStimuli stimuli;
  stimuli.time_shift_s = o.time_shift_s;
  if (!o.prior_offset.empty()) {
    stimuli.prior_offset_m = parse_offset_m(o.prior_offset, "--prior-offset-m");
  }
  if (!std::isfinite(o.time_shift_s) || o.time_shift_s < 0.0)
    throw InputError("--time-shift-s", "must be a finite time >= 0 s");
  const sweep::ReplayResult result = sweep::replay_pings(scenario, *client, o.tolerance, stimuli);
  for (size_t i = 0; i < result.pings.size(); ++i) {
    const auto& p = result.pings[i];
    std::cout << "ping " << i + 1 << ": " << to_string(p.judgement.verdict);
    if (p.judgement.attribution != sweep::Attribution::kNone) {
      std::cout << " (" << to_string(p.judgement.attribution) << ")";
    }
    std::cout << "  estimator " << to_string(p.outcome.kind) << " err_m "
              << number(p.judgement.est_err_m) << ", oracle err_m "
              << number(p.judgement.oracle_err_m) << ", tolerance_m "
              << number(p.judgement.tolerance_m) << (p.truth_recorded ? "" : " (vs oracle fix)");
    if (!p.outcome.reason.empty()) std::cout << "; reason: " << p.outcome.reason;
    if (!p.note.empty()) std::cout << "; recorded: " << p.note;
    std::cout << "\n";
  }
  const int failing = result.failing();
  std::cout << "replay: " << failing << " of " << result.pings.size() << " pings fail with " << spec
            << "\n";
  set_exit_code(failing > 0 ? kExitFailures : kExitOk);
}

void setup_replay(CLI::App& app) {
  auto o = std::make_shared<ReplayCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Replay the recorded pings of a scenario file (a reproducer) against an estimator, judged "
      "by the oracle as a sweep judges a cell (a fuzz reproducer: re-checked by its property, as "
      "`fuzz --replay` does). Exit 1 while a ping still fails, 0 once fixed.");
  cmd->add_option("file", o->file, "scenario file with `pings:` (e.g. DIR/reproducers/R1.yaml)")
      ->required();
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kFile);
  cmd->add_option("--noise-sigma-s", o->tolerance.noise_sigma_s,
                  "timing noise the pings were recorded with (s, 1 sigma); widens the tolerance")
      ->capture_default_str();
  add_tolerance_options(*cmd, o->tolerance);
  cmd->add_option("--seed", o->seed, "the estimator's create() seed")->capture_default_str();
  cmd->add_option(
      "--prior-offset-m", o->prior_offset,
      "give every ping a dead-reckoning prior at its recorded truth plus DX,DY[,DZ] (m)");
  cmd->add_option("--time-shift-s", o->time_shift_s,
                  "add this time to every ping (s; e.g. 1e8: the same pings after three years)")
      ->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("replay",
                          "replay a reproducer (a scenario file of pings) against an estimator",
                          setup_replay);

}  // namespace lblcheck::cli
