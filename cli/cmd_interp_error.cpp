// `lblcheck interp-error`: how wrong the paper's bilinear interpolation in a
// reply-time table is, against the exact time (distance / c), on a grid ten
// times finer than the table's (the paper's Figure 11).
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "replies/interp_error.h"
#include "replies/paper_figures.h"
#include "replies/reply_table_csv.h"
#include "reports/csv_writer.h"
#include "reports/number_format.h"
#include "reports/plot.h"
#include "reports/provenance.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::cli {
namespace {

struct InterpErrorOptions {
  std::string scenario, table, output_dir;
  int refine = 10;
  int threads = 0;
};

std::string fmt(double v) {
  return reports::format_significant(v, 4);
}

void run_interp_error(const InterpErrorOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  const ReplyTable table = load_reply_table(options.table);
  require_table_matches(table, scenario, options.table);
  const InterpErrorResult result = interpolation_error(table, options.refine, options.threads);
  const std::filesystem::path dir = options.output_dir;
  ensure_directory(dir);
  const TableGrid& fine = result.fine;
  const double c = result.sound_speed_mps;
  {
    reports::write_csv_sidecar(
        dir / "interp_error.csv", reports::this_run_provenance(scenario_fingerprint(scenario)),
        {{"scenario", scenario.name},
         {"table", options.table},
         {"model", table.model},
         {"sound_speed_mps", c},
         {"refine", options.refine},
         {"note",
          "interpolation error of the table against distance / sound speed on a grid "
          "`refine` times finer; error = interpolated - exact, empty = no reply"}});
    reports::CsvWriter csv(dir / "interp_error.csv",
                           {"x_m", "y_m", "beacon", "error_s", "error_m"});
    for (int ix = 0; ix < fine.nx; ++ix)
      for (int iy = 0; iy < fine.ny; ++iy)
        for (const InterpErrorMap& map : result.beacons) {
          const double e = map.error_s[static_cast<std::size_t>(iy) * fine.nx + ix];
          csv.row({fine.x_m(ix), fine.y_m(iy), map.beacon.id, e, e * c});
        }
    csv.commit();
  }
  std::cout << "interpolation error of " << options.table << " (" << table.model << ", spacing "
            << fmt(table.spacing_m) << " m) on a " << fine.nx << " x " << fine.ny << " grid:\n";
  for (const InterpErrorMap& map : result.beacons) {
    const std::string png = "interp_error_" + file_name_part(map.beacon.id) + ".png";
    reports::render_heatmap(interp_error_map(result, map, table), dir / png);
    std::cout << "  " << map.beacon.id << ": max |error| " << fmt(map.max_abs_error_s * c) << " m ("
              << fmt(map.max_abs_error_s) << " s) at (" << fmt(map.max_x_m) << ", "
              << fmt(map.max_y_m) << ") m, " << fmt(map.max_distance_to_beacon_m)
              << " m from the beacon; RMS " << fmt(map.rms_error_s * c) << " m";
    if (map.no_reply_points) std::cout << "; " << map.no_reply_points << " points without reply";
    std::cout << "  -> " << png << "\n";
  }
  if (table.model != "exact")
    std::cout << "note: this " << table.model
              << " table's times include the trigger delay (reply time - distance / c), so "
                 "the error is that delay plus the interpolation error; build an exact table "
                 "for the interpolation error alone\n";
  std::cout << "why near the beacons: the range r(x, y) has curvature ~ 1/r and bilinear "
               "interpolation errs by up to h^2/8 x curvature (h = spacing), so the error peaks "
               "in the cells touching a beacon and fades as 1/r away from it\n";
  set_exit_code(kExitOk);
}

void setup_interp_error_command(CLI::App& app) {
  auto options = std::make_shared<InterpErrorOptions>();
  auto* command = app.add_subcommand(
      "interp-error",
      "Bilinear interpolation error of a reply-time table against the exact time (distance / "
      "sound speed) on a finer grid, per beacon (the paper's Figure 11): DIR/interp_error.csv "
      "(x_m,y_m,beacon,error_s,error_m) and DIR/interp_error_BEACON.png.");
  add_scenario_option(*command, options->scenario, ScenarioDefault::kPaper,
                      "the one the table was built for");
  command->add_option("--table", options->table, "Table CSV written by 'lblcheck table'")
      ->required();
  command->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")
      ->required();
  command
      ->add_option("--refine", options->refine,
                   "How many times finer than the table the error grid is (1 .. 1000)")
      ->default_val(10);
  add_threads_option(*command, options->threads);
  command->callback([options] { run_interp_error(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("interp-error",
                          "bilinear interpolation error of a reply-time table (Figure 11)",
                          setup_interp_error_command);

}  // namespace lblcheck::cli
