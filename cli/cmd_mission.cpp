// `lblcheck mission`: the paper's HIL lawnmower mission with an estimator
// under test. Streams DIR/pings.csv as it flies (a crash keeps the pings so
// far), then writes DIR/summary.json and DIR/trajectory.png (Figures 8-10, 12).
// Exit 1 when the mission stopped early or pings went without a fix.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "cli/mission_flags.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "reports/json_io.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sim/mission_files.h"
#include "sim/mission_report.h"
#include "sim/mission_runner.h"
#include "transport/estimator_client.h"

namespace lblcheck::cli {
namespace {

struct MissionCliOptions {
  std::string scenario;
  EstimatorFlags estimator;
  RunControl run;
  MissionFlags flags;
  std::string output_dir;
};

void run(MissionCliOptions& o) {
  const Scenario scenario = load_scenario(o.scenario);
  const sim::MissionOptions mission = resolve_mission_options(o.flags);
  const EstimatorUnderTest estimator =
      resolve_estimator(o.estimator, scenario.estimator, mission.seed);
  if (!scenario.mission) {
    throw InputError(scenario.source, "mission", "the scenario has no mission");
  }

  const std::filesystem::path dir = o.output_dir;
  sim::MissionControl control;
  const InterruptibleRun interruptible(o.run);
  control.stop = o.run.stop;
  const sim::MissionResult result =
      sim::fly_mission_to_dir(scenario, mission, estimator.spec, estimator.options, dir, control);
  export_mission(o.flags, result, dir);
  const sim::MissionStats s = sim::mission_stats(result.pings);
  result_out() << "mission: " << s.pings << " pings, " << s.fixes << " fixes (fix rate "
               << s.fix_rate << "), error mean " << s.error_mean_m << " m, RMS " << s.error_rms_m
               << " m, max " << s.error_max_m << " m\n";
  for (const sim::MissingInterval& m : sim::missing_intervals(result.pings)) {
    result_out() << "  no fix t " << m.t_start_s << ".." << m.t_end_s << " s (" << m.pings
                 << " pings) from (" << m.start_end_m.x() << ", " << m.start_end_m.y() << ") to ("
                 << m.end_end_m.x() << ", " << m.end_end_m.y() << ")\n";
  }
  result_out() << "outputs: " << (dir / "pings.csv").string() << ", "
               << (dir / "summary.json").string() << ", " << (dir / "trajectory.png").string()
               << "\n";
  if (!result.complete) {
    log_warning() << "lblcheck mission: stopped early: " << result.stop_reason
                  << " (pings so far in " << (dir / "pings.csv").string() << ")\n";
  }
  set_exit_code(!result.complete || s.fixes < s.pings ? kExitFailures : kExitOk);
}

void setup_mission(CLI::App& app) {
  auto o = std::make_shared<MissionCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mission",
      "Fly the scenario's lawnmower mission (HIL simulation) with an estimator: each ping the "
      "estimator gets the LBL round-trip times at the true position plus the depth. Writes "
      "DIR/pings.csv (streamed), DIR/summary.json (fix rate, error statistics, where fixes were "
      "missing) and DIR/trajectory.png. Exit 1 when pings went without a fix or the mission "
      "stopped early.");
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper);
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kScenarioElsePaperLike);
  add_mission_options(*cmd, o->flags, "simulator", "estimator");
  cmd->add_option("-o,--output", o->output_dir, "output folder")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("mission",
                          "fly the scenario's lawnmower mission with an estimator (HIL simulation)",
                          setup_mission);

}  // namespace lblcheck::cli
