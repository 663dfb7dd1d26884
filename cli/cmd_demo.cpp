// `lblcheck demo -o DIR`: the paper reproduced end to end with the estimator
// under test (default builtin:paper-like); demo/ builds every section and
// the page. Exit 1 when the sweep finds an ESTIMATOR_DEFECT region (the demo
// working).
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/exit_codes.h"
#include "core/run_control.h"
#include "demo/demo_options.h"

namespace lblcheck::cli {
namespace {

struct DemoFlags {
  demo::DemoOptions demo;
  EstimatorFlags estimator;
  RunControl run;
};

void run(DemoFlags& f) {
  f.run.on_progress = [](const std::string& line) { log_progress("demo: " + line); };
  // The seed every estimator gets by default: the demo has no --seed.
  f.demo.estimator = resolve_estimator(f.estimator, {}, EstimatorOptions{}.seed);
  f.demo.threads = f.run.threads;
  const demo::DemoResult result =
      demo::run_demo(f.demo, [&](const std::string& line) { f.run.progress(line); });
  set_exit_code(result.estimator_defect ? kExitFailures : kExitOk);
}

void setup_demo(CLI::App& app) {
  auto f = std::make_shared<DemoFlags>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Reproduce the paper end to end: the sweep that shows the central hole, a mission with "
      "exact times, the trigger study, the model comparison (GRT vs image method, Figure 6) in "
      "DIR/models/, reply-time tables at the scenario's trigger levels and a mission with each, "
      "the worst table again in closed loop; DIR/index.html links them all. Exit 1 when an "
      "ESTIMATOR_DEFECT region "
      "is found.");
  add_scenario_option(*cmd, f->demo.scenario, ScenarioDefault::kPaper);
  add_estimator_options(*cmd, f->estimator, EstimatorDefault::kPaperLike);
  cmd->add_option("--sweep-spacing-m", f->demo.sweep_spacing_m, "sweep base grid spacing (m)")
      ->capture_default_str();
  cmd->add_option("--table-spacing-m", f->demo.table_spacing_m,
                  "reply-time table spacing (m); must divide the receiver area")
      ->capture_default_str();
  add_run_control_options(*cmd, f->run);
  cmd->add_option("-o,--output", f->demo.output_dir, "output folder")->required();
  cmd->callback([f] { run(*f); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("demo",
                          "the paper end to end: sweep, missions, models, trigger study, tables",
                          setup_demo);

}  // namespace lblcheck::cli
