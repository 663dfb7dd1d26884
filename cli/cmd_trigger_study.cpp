// `lblcheck trigger-study`: what each trigger level of a scenario does to
// the reply times over the receiver area (the paper's Figures 8 to 10 and its
// bound A = R Q / r_max): where the direct path triggers, where a later
// arrival does (and the range error it causes), where nothing does.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "acoustics/signal.h"
#include "cli/command_registry.h"
#include "cli/log_output.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/atomic_file.h"
#include "core/exit_codes.h"
#include "replies/direct_map_report.h"
#include "replies/paper_figures.h"
#include "replies/trigger_study.h"
#include "reports/csv_writer.h"
#include "reports/number_format.h"
#include "reports/plot.h"
#include "reports/provenance.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::cli {
namespace {

struct TriggerStudyCommandOptions {
  std::string scenario, output_dir;
  TriggerStudyOptions study;
};

std::string significant(double v, int digits = 4) {
  return reports::format_significant(v, digits);
}

// The sidecar of one of the study's CSV files: provenance, scenario, model,
// spacing and the file's own fields.
void write_study_sidecar(const std::filesystem::path& csv, const Scenario& scenario,
                         const TriggerStudyCommandOptions& options, const nlohmann::json& fields) {
  nlohmann::json all = {{"scenario", scenario.name},
                        {"model", options.study.model},
                        {"spacing_m", options.study.spacing_m}};
  all.update(fields);
  reports::write_csv_sidecar(csv, reports::this_run_provenance(scenario_fingerprint(scenario)),
                             all);
}

// A level's and beacon's figure: PREFIX_LEVEL_BEACON.png.
std::string cell_png(const std::string& prefix, const TriggerStudyCell& c) {
  return prefix + "_" + file_name_part(significant(c.level)) + "_" + file_name_part(c.beacon_id) +
         ".png";
}

// DIR/direct_map.csv (a row per level, node and beacon) and a map per level
// and beacon of where the direct path is shadowed or out-triggered.
void write_direct_map(const Scenario& scenario, const TriggerStudyCommandOptions& options,
                      const TriggerStudyResult& result, const std::filesystem::path& dir) {
  write_direct_map_csv(scenario, options.study, result, dir / "direct_map.csv");
  for (const TriggerStudyCell& c : result.cells) {
    reports::render_heatmap(direct_status_map(result, c, scenario.beacons),
                            dir / cell_png("direct_map", c));
  }
}

void run_trigger_study_command(const TriggerStudyCommandOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  const TriggerStudyResult result = run_trigger_study(scenario, options.study);
  const std::filesystem::path dir = options.output_dir;
  ensure_directory(dir);
  const double paper_bound = trigger_level_bound(scenario.signal, 150.0);
  {
    write_study_sidecar(
        dir / "trigger_study.csv", scenario, options,
        {{"r_max_m", result.r_max_m},
         {"trigger_level_bound", result.level_bound},
         {"note", "fractions are of the grid nodes; range errors over the nodes that replied"}});
    reports::CsvWriter csv(dir / "trigger_study.csv",
                           {"level", "beacon", "direct_fraction", "later_fraction", "none_fraction",
                            "max_range_error_m", "mean_range_error_m"});
    for (const TriggerStudyCell& c : result.cells)
      csv.row({c.level, c.beacon_id, c.direct_fraction, c.later_fraction, c.none_fraction,
               c.max_range_error_m, c.mean_range_error_m});
    csv.commit();
  }
  result_out() << "trigger study, scenario " << scenario.name << ", model " << options.study.model
               << ", " << result.grid.nx << " x " << result.grid.ny << " nodes\n"
               << "bound: R Q / r_max = " << significant(result.level_bound)
               << " V for r_max = " << significant(result.r_max_m)
               << " m (largest beacon-to-area distance); the paper's "
               << significant(paper_bound, 2) << " V is for its rounded r_max = 150 m\n";
  if (options.study.direct_map) write_direct_map(scenario, options, result, dir);
  for (const TriggerStudyCell& c : result.cells) {
    const std::string png = cell_png("range_error", c);
    reports::render_heatmap(trigger_range_error_map(result, c, scenario.beacons), dir / png);
    result_out() << "  level " << significant(c.level) << " V ("
                 << (c.level <= result.level_bound ? "<= bound" : "ABOVE bound") << ") beacon "
                 << c.beacon_id << ": direct " << significant(100 * c.direct_fraction, 3)
                 << "%, later " << significant(100 * c.later_fraction, 3) << "%, none "
                 << significant(100 * c.none_fraction, 3) << "%; range error max "
                 << significant(c.max_range_error_m) << " m, mean "
                 << significant(c.mean_range_error_m) << " m  -> " << png << "\n";
  }
  set_exit_code(kExitOk);
}

void setup_trigger_study_command(CLI::App& app) {
  auto options = std::make_shared<TriggerStudyCommandOptions>();
  options->study.threads = 0;
  auto* command = app.add_subcommand(
      "trigger-study",
      "For each trigger level of the scenario: the fraction of the receiver area where the "
      "direct path triggers, where a later arrival does (with the range error it causes) and "
      "where nothing does, per beacon, beside the bound R Q / r_max. Writes "
      "DIR/trigger_study.csv and a range-error map per level and beacon.");
  add_scenario_option(*command, options->scenario, ScenarioDefault::kPaper);
  command->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")
      ->required();
  command
      ->add_option("--model", options->study.model,
                   "Acoustic model: image (method of images) or grt (Gaussian ray tracing)")
      ->default_val("image");
  command
      ->add_option("--spacing-m", options->study.spacing_m,
                   "Distance between grid nodes, metres (must divide the area's extents)")
      ->default_val(1.0);
  command->add_flag("--direct-map", options->study.direct_map,
                    "Also write DIR/direct_map.csv and a map per level and beacon of where the "
                    "direct path is shadowed (no direct eigen-ray) or out-triggered (a bounce "
                    "gives the reply time)");
  add_threads_option(*command, options->study.threads);
  command->callback([options] { run_trigger_study_command(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND(
    "trigger-study",
    "per trigger level: where the direct path, a later arrival or nothing triggers",
    setup_trigger_study_command);

}  // namespace lblcheck::cli
