// `lblcheck demo -o DIR`: the paper reproduced end to end with the estimator
// under test (default builtin:paper-like); demo/ builds every section and
// the page. Exit 1 when the sweep finds an ESTIMATOR_DEFECT region (the demo
// working).
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "core/exit_codes.h"
#include "demo/demo_options.h"

namespace lblcheck::cli {
namespace {

void run(const demo::DemoOptions& o) {
  const demo::DemoResult result = demo::run_demo(
      o, [](const std::string& line) { std::cout << "demo: " << line << std::endl; });
  set_exit_code(result.estimator_defect ? kExitFailures : kExitOk);
}

void setup_demo(CLI::App& app) {
  auto o = std::make_shared<demo::DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Reproduce the paper end to end: the sweep that shows the central hole, a mission with "
      "exact times, the trigger study, the model comparison (GRT vs image method, Figure 6) in "
      "DIR/models/, reply-time tables at the scenario's trigger levels and a mission with each, "
      "the worst table again in closed loop; DIR/index.html links them all. Exit 1 when an "
      "ESTIMATOR_DEFECT region "
      "is found.");
  cmd->add_option("--scenario", o->scenario, "scenario file, or `paper` (built in)")
      ->capture_default_str();
  cmd->add_option("--estimator", o->estimator,
                  "estimator under test: builtin:NAME | PATH.so | exec:COMMAND | tcp://HOST:PORT")
      ->capture_default_str();
  cmd->add_option("--sweep-spacing-m", o->sweep_spacing_m, "sweep base grid spacing (m)")
      ->capture_default_str();
  cmd->add_option("--table-spacing-m", o->table_spacing_m,
                  "reply-time table spacing (m); must divide the receiver area")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0 = one per core)")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output_dir, "output folder")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("demo", setup_demo);

}  // namespace lblcheck::cli
