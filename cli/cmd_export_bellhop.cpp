// `lblcheck export-bellhop`: the scenario as a Bellhop environment for one
// beacon as the source (scenarios/bellhop_env.h), so users can run Bellhop,
// the model acoustic engineers already use, on the same site.
#include <algorithm>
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
  const std::string root = "lblcheck_" + o.beacon;
  const std::filesystem::path env_file = dir / (root + ".env");
  write_file_atomic(env_file, env.env_text);
  // BELLHOP3D reads the bathymetry from FILEROOT.bty beside the .env.
  if (!env.bty_text.empty()) write_file_atomic(dir / (root + ".bty"), env.bty_text);
  std::string csv = env.three_d ? "index,x_m,y_m,range_km,bearing_deg,polar_range_index,"
                                  "polar_bearing_index,offset_m\n"
                                : "index,x_m,y_m,range_km\n";
  for (const BellhopReceiver& r : env.receivers) {
    char row[256];
    if (env.three_d) {
      std::snprintf(row, sizeof row, "%d,%.10g,%.10g,%.10g,%.10g,%d,%d,%.10g\n", r.index, r.x_m,
                    r.y_m, r.range_km, r.bearing_deg, r.polar_range_index, r.polar_bearing_index,
                    r.offset_m);
    } else {
      std::snprintf(row, sizeof row, "%d,%.10g,%.10g,%.10g\n", r.index, r.x_m, r.y_m, r.range_km);
    }
    csv += row;
  }
  write_file_atomic(dir / "receivers.csv", csv);
  if (env.three_d) {
    double worst_offset_m = 0.0;
    for (const BellhopReceiver& r : env.receivers)
      worst_offset_m = std::max(worst_offset_m, r.offset_m);
    result_out() << "export-bellhop: " << env_file.string() << " and " << root << ".bty (source "
                 << o.beacon << ", a sloping bottom: BELLHOP3D, " << env.ranges_km.size()
                 << " ranges x " << env.bearings_deg.size() << " bearings for "
                 << env.receivers.size() << " grid receivers, each within " << worst_offset_m
                 << " m of its polar receiver; receivers.csv maps them)\n"
                 << "  run: bellhop3d.exe " << (dir / root).string() << "   (writes " << root
                 << ".arr, the arrivals: '3D', which --times arr: does not read)\n";
  } else {
    result_out() << "export-bellhop: " << env_file.string() << " (source " << o.beacon << ", "
                 << env.ranges_km.size() << " receiver ranges for " << env.receivers.size()
                 << " grid receivers; receivers.csv maps them back)\n"
                 << "  run: bellhop.exe " << (dir / root).string() << "   (writes " << root
                 << ".arr, the arrivals)\n";
  }
  set_exit_code(kExitOk);
}

void setup_export_bellhop(CLI::App& app) {
  auto o = std::make_shared<ExportBellhopOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-bellhop",
      "Write the scenario as a Bellhop environment (.env, Acoustics Toolbox format) with one "
      "beacon as the source and the scenario's receiver grid as the receivers (by horizontal "
      "range; DIR/receivers.csv maps each grid receiver to its range), for an arrivals run "
      "('A'). A flat bottom is written for BELLHOP, range-symmetric: no .ssp or .bty is needed. "
      "A sloping bottom (water.bathymetry) is written for BELLHOP3D: DIR/lblcheck_BEACON.bty "
      "holds the plane, the receivers lie on a polar grid (ranges x bearings) as fine as the "
      "receiver grid, and receivers.csv names the polar receiver standing in for each grid "
      "receiver and how far it is. docs/bellhop.md says how to run it.");
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper);
  cmd->add_option("--beacon", o->beacon, "the source beacon's id (e.g. B1)")->required();
  cmd->add_option("-o,--output", o->output_dir, "output folder (created if missing)")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("export-bellhop", "write a Bellhop .env of the site for one beacon",
                          setup_export_bellhop);

}  // namespace lblcheck::cli
