// `lblcheck replay-log FILE.csv`: a log of pings recorded at sea (or a
// mission's pings.csv) through the estimator under test and the oracle,
// into a report folder (docs/log-format.md). Exit 1 when the estimator
// fails pings the oracle fixes, or create() fails.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "cli/tolerance_options.h"
#include "core/exit_codes.h"
#include "logs/log_replay.h"
#include "logs/log_report.h"
#include "logs/ping_log.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct ReplayLogCliOptions {
  std::string log_file;
  std::string scenario;
  EstimatorFlags estimator;
  RunControl run;  // Ctrl-C only: a log is one sequence, replayed on one thread
  uint64_t seed = 1;
  logs::LogReplayOptions replay;
  std::string output_dir;
  std::string export_format;  // "" or "tum"
};

void print_stats(const std::string& label, const std::optional<HorizontalErrorStats>& e) {
  if (!e || e->count == 0) {
    return;
  }
  result_out() << "  " << label << ": median " << e->median_m << " m, p95 " << e->p95_m
               << " m, CEP50 " << e->cep50_m << " m, CEP95 " << e->cep95_m << " m, 2DRMS "
               << e->drms2_m << " m (" << e->count << " fixes)\n";
}

void run(ReplayLogCliOptions& o) {
  const Scenario scenario = load_scenario(o.scenario);
  const EstimatorUnderTest estimator = resolve_estimator(o.estimator, scenario.estimator, o.seed);
  const logs::PingLog log = logs::load_ping_log(o.log_file, scenario);
  const InterruptibleRun interruptible(o.run);
  const logs::LogReplayResult result =
      logs::replay_log(log, scenario, estimator, o.replay, o.run.stop);
  const std::filesystem::path dir = o.output_dir;
  logs::write_log_report(log, scenario, result, o.replay, dir);
  if (o.export_format == "tum") logs::write_log_tum(log, result, dir);
  const logs::LogStats s = logs::log_stats(log, result);
  result_out() << "replay-log: " << s.pings << " pings, " << s.estimator_fixes
               << " estimator fixes (fix rate " << s.fix_rate << "), " << s.oracle_fixes
               << " oracle fixes, " << s.outlier_pings
               << " with an outlier rejected by the oracle\n";
  print_stats("estimator minus oracle", s.estimator_minus_oracle);
  print_stats("estimator vs truth", s.estimator_vs_truth);
  print_stats("oracle vs truth", s.oracle_vs_truth);
  if (result.create_failure) {
    result_out() << "replay-log: the estimator could not be created: " << *result.create_failure
                 << "\n";
  }
  result_out() << "replay-log: " << s.estimator_failures
               << " pings fail for the estimator where the oracle fixes; report in " << dir.string()
               << " (results.csv, summary.json, trajectory.png, error.png, junit.xml)\n";
  if (!result.complete) {
    log_warning() << "lblcheck replay-log: stopped early after " << s.pings << " of "
                  << log.pings.size() << " pings\n";
  }
  const bool failed = result.create_failure || s.estimator_failures > 0 || !result.complete;
  set_exit_code(failed ? kExitFailures : kExitOk);
}

void setup_replay_log(CLI::App& app) {
  auto o = std::make_shared<ReplayLogCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay-log",
      "Replay a log of pings recorded at sea (CSV: t_s, a reply-time column per beacon, depth_m, "
      "optional heading_deg, speed_mps and truth x_m,y_m or lat,lon; docs/log-format.md) or a "
      "mission's pings.csv through the estimator and the oracle. Writes DIR/results.csv, "
      "summary.json (fix rate, residuals per beacon, estimator minus oracle, error against the "
      "truth: median, p95, CEP50, CEP95, 2DRMS, outlier pings, gaps), trajectory.png, error.png "
      "and junit.xml. Exit 1 when the estimator fails pings the oracle fixes.");
  cmd->add_option("log", o->log_file, "the log (CSV with a header row)")->required();
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper,
                      "gives the beacons (their ids name the log's reply columns), the sound "
                      "speed, the turnaround and, for lat/lon truth, the origin");
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kScenarioElsePaperLike);
  cmd->add_option("--seed", o->seed, "the estimator's create() seed")->capture_default_str();
  cmd->add_option("--noise-sigma-s", o->replay.tolerance.noise_sigma_s,
                  "one-way timing noise of the log (s, 1 sigma): widens the tolerance and sets "
                  "the oracle's outlier threshold")
      ->capture_default_str();
  add_tolerance_options(*cmd, o->replay.tolerance);
  cmd->add_option("-o,--output", o->output_dir, "report folder")->required();
  cmd->add_option("--export", o->export_format,
                  "tum: also write DIR/estimate.tum, DIR/oracle.tum and (with a truth) "
                  "DIR/truth.tum, the trajectories in the TUM format evo reads (evo_ape tum "
                  "DIR/truth.tum DIR/estimate.tum)")
      ->check(CLI::IsMember({"tum"}));
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("replay-log",
                          "replay a recorded log of pings through an estimator and the oracle",
                          setup_replay_log);

}  // namespace lblcheck::cli
