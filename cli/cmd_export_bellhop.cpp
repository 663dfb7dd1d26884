// `lblcheck export-bellhop`: the scenario as a Bellhop environment for one
// beacon as the source (scenarios/bellhop_env.h), so users can run Bellhop,
// the model acoustic engineers already use, on the same site.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/log_output.h"
#include "cli/scenario_option.h"
#include "core/atomic_file.h"
#include "core/exit_codes.h"
#include "scenarios/bellhop_env.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct ExportBellhopOptions {
  std::string scenario, beacon, output_dir;
};

void run(const ExportBellhopOptions& o) {
  const Scenario scenario = load_scenario(o.scenario);
  const BellhopEnvironment env = bellhop_environment(scenario, o.beacon);
  const std::filesystem::path dir = o.output_dir;
  ensure_directory(dir);
  const std::filesystem::path env_file = dir / ("lblcheck_" + o.beacon + ".env");
  write_file_atomic(env_file, env.env_text);
  std::string csv = "index,x_m,y_m,range_km\n";
  for (const BellhopReceiver& r : env.receivers) {
    char row[160];
    std::snprintf(row, sizeof row, "%d,%.10g,%.10g,%.10g\n", r.index, r.x_m, r.y_m, r.range_km);
    csv += row;
  }
  write_file_atomic(dir / "receivers.csv", csv);
  result_out() << "export-bellhop: " << env_file.string() << " (source " << o.beacon << ", "
               << env.ranges_km.size() << " receiver ranges for " << env.receivers.size()
               << " grid receivers; receivers.csv maps them back)\n"
               << "  run: bellhop.exe " << (dir / ("lblcheck_" + o.beacon)).string()
               << "   (writes lblcheck_" << o.beacon << ".arr, the arrivals)\n";
  set_exit_code(kExitOk);
}

void setup_export_bellhop(CLI::App& app) {
  auto o = std::make_shared<ExportBellhopOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-bellhop",
      "Write the scenario as a Bellhop environment (.env, Acoustics Toolbox format) with one "
      "beacon as the source and the scenario's receiver grid as the receivers (by horizontal "
      "range; DIR/receivers.csv maps each grid receiver to its range), for an arrivals run "
      "('A'). The water is range-independent with a flat bottom: no .ssp or .bty is needed. "
      "docs/bellhop.md says how to run it.");
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper);
  cmd->add_option("--beacon", o->beacon, "the source beacon's id (e.g. B1)")->required();
  cmd->add_option("-o,--output", o->output_dir, "output folder (created if missing)")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("export-bellhop", "write a Bellhop .env of the site for one beacon",
                          setup_export_bellhop);

}  // namespace lblcheck::cli
