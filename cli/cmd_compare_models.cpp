// `lblcheck compare-models`: the paper's evaluation of the Gaussian ray
// tracer (Figure 6): the std of the GRT signal minus the image-method signal
// for every receiver of the scenario's grid and every beacon, as
// DIR/model_std.csv, a plot per receiver number (DIR/model_std.png) and a map
// over the square (DIR/model_std_map.png).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/exit_codes.h"
#include "replies/model_std_report.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct CompareOptions {
  std::string scenario = "paper";
  std::string output_dir;
  ModelStdReportOptions report;  // fan (empty: the scenario's), weights, threads
};

void run_compare(const CompareOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  const std::filesystem::path dir = options.output_dir;
  const ModelStdReport report = write_model_std_report(scenario, options.report, dir);
  const ModelStdRow& worst = report.worst_row();
  char line[200];
  std::snprintf(line, sizeof line,
                "%zu receiver-beacon pairs (%s); largest std_rel %.3g at receiver %d, beacon %d "
                "(%.1f m range)\n",
                report.rows.size(), report.what.c_str(), worst.std_rel, worst.receiver,
                worst.beacon, worst.range_m);
  std::cout << line << "wrote " << (dir / "model_std.csv").string() << ", model_std.png, "
            << "model_std_map.png\n";
  set_exit_code(kExitOk);
}

void setup_compare_models_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  auto* command = app.add_subcommand(
      "compare-models",
      "The paper's evaluation of Gaussian ray tracing (Figure 6): for every receiver of the "
      "scenario's grid and every beacon (the source, by reciprocity), the standard deviation of "
      "the GRT signal minus the image-method signal over the signal window (volts) and that std "
      "relative to the RMS of the image-method signal. Writes DIR/model_std.csv "
      "(receiver,beacon,x_m,y_m,range_m,std,std_rel; receivers and beacons numbered from 1), "
      "DIR/model_std.png and DIR/model_std_map.png. Needs isovelocity water (the image method).");
  add_scenario_option(*command, options->scenario, ScenarioDefault::kPaper);
  command->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")
      ->required();
  command->add_option("--fan", options->report.fan,
                      "Ray fan: uniform (declination x azimuth grid) or equal-solid-angle "
                      "(azimuth count ~ cos(declination)); default: the scenario's grt.fan");
  command
      ->add_option("--weights", options->report.weights,
                   "normalized: each eigen-ray's Gaussian weights sum to exactly 1; quadrature: "
                   "the raw fan sum W(q) dOmega / (pi C / a), whose error near the vertical "
                   "shows close to a beacon")
      ->capture_default_str();
  add_threads_option(*command, options->report.threads, ZeroThreads::kRefused);
  command->callback([options] { run_compare(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("compare-models",
                          "Gaussian ray tracing against the image method over the grid (Figure 6)",
                          setup_compare_models_command);

}  // namespace lblcheck::cli
