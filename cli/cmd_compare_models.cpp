// `lblcheck compare-models`: the paper's evaluation of the Gaussian ray
// tracer (Figure 6): the std of the GRT signal minus the image-method signal
// for every receiver of the scenario's grid and every beacon, as
// DIR/model_std.csv, a plot per receiver number (DIR/model_std.png) and a map
// over the square (DIR/model_std_map.png).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "acoustics/grt_compare.h"
#include "cli/command_registry.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "reports/csv_writer.h"
#include "reports/plot.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct CompareOptions {
  std::string scenario = "paper";
  std::string output_dir;
  std::string fan;  // empty: the scenario's
  std::string weights = "normalized";
  int threads = 0;  // 0: every hardware thread
};

reports::Series beacon_marks(const Scenario& s) {
  reports::Series marks;
  marks.label = "beacons";
  marks.style = reports::SeriesStyle::kCircles;
  for (const Beacon& b : s.beacons) {
    marks.x.push_back(b.pos_end_m.x());
    marks.y.push_back(b.pos_end_m.y());
  }
  return marks;
}

void plot_per_receiver(const std::vector<ModelStdRow>& rows, const Scenario& s,
                       const std::string& what, const std::filesystem::path& png) {
  reports::LinePlot plot;
  plot.title = "GRT vs image method (" + what + "), scenario " + s.name;
  plot.x_label = "receiver number (column-wise from the lower-left)";
  plot.y_label = "std of GRT - image signal (V)";
  for (size_t b = 0; b < s.beacons.size(); ++b) {
    reports::Series series;
    series.label = "beacon " + std::to_string(b + 1) + " (" + s.beacons[b].id + ")";
    for (const ModelStdRow& r : rows) {
      if (r.beacon != static_cast<int>(b) + 1) continue;
      series.x.push_back(r.receiver);
      series.y.push_back(r.std);
    }
    plot.series.push_back(std::move(series));
  }
  reports::render_line_plot(plot, png);
}

void plot_map(const std::vector<ModelStdRow>& rows, const Scenario& s, const std::string& what,
              const std::filesystem::path& png) {
  const ReceiverGrid& g = s.grid;
  reports::Heatmap map;
  map.title = "worst std_rel over the beacons (" + what + ")";
  map.colourbar_label = "std / RMS of the image-method signal (log)";
  map.x0 = g.x0_m;
  map.y0 = g.y0_m;
  map.x1 = g.x1_m;
  map.y1 = g.y1_m;
  map.nx = g.nx;
  map.ny = g.ny;
  map.log_scale = true;
  map.values.assign(static_cast<size_t>(g.nx) * g.ny, 1e-16);  // log scale: a floor for exact 0
  for (const ModelStdRow& r : rows) {
    const int index = r.receiver - 1;  // column-wise: index = ix * ny + iy
    const size_t cell = static_cast<size_t>(index % g.ny) * g.nx + index / g.ny;
    map.values[cell] = std::max(map.values[cell], r.std_rel);
  }
  map.overlays.push_back(beacon_marks(s));
  reports::render_heatmap(map, png);
}

void run_compare(const CompareOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  ModelComparisonSetup setup;
  setup.water = scenario.water;
  setup.tone = scenario.signal;
  setup.beacons = scenario.beacons;
  GrtParams params = scenario.grt;
  if (!options.fan.empty()) params.fan = options.fan;
  setup.grt = GrtOptions::from_params(params, scenario.max_bounces, "--fan");
  if (options.weights != "normalized" && options.weights != "quadrature")
    throw InputError("--weights",
                     "expected normalized or quadrature, got '" + options.weights + "'");
  setup.grt.normalize_weights = options.weights == "normalized";
  setup.threads = options.threads;
  for (int i = 0; i < scenario.grid.size(); ++i)
    setup.receivers_end_m.push_back(scenario.grid.point(i));
  const std::vector<ModelStdRow> rows = compare_models(setup);

  const std::filesystem::path dir = options.output_dir;
  ensure_directory(dir);
  {
    reports::CsvWriter csv(dir / "model_std.csv",
                           {"receiver", "beacon", "x_m", "y_m", "range_m", "std", "std_rel"});
    for (const ModelStdRow& r : rows)
      csv.row({r.receiver, r.beacon, r.x_m, r.y_m, r.range_m, r.std, r.std_rel});
    csv.commit();
  }
  const std::string what = std::string(to_string(setup.grt.fan)) + " fan, " + options.weights;
  plot_per_receiver(rows, scenario, what, dir / "model_std.png");
  plot_map(rows, scenario, what, dir / "model_std_map.png");

  const auto worst = std::max_element(
      rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.std_rel < b.std_rel; });
  char line[200];
  std::snprintf(line, sizeof line,
                "%zu receiver-beacon pairs (%s); largest std_rel %.3g at receiver %d, beacon %d "
                "(%.1f m range)\n",
                rows.size(), what.c_str(), worst->std_rel, worst->receiver, worst->beacon,
                worst->range_m);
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
  command
      ->add_option("--scenario", options->scenario,
                   "Scenario: 'paper' (built-in) or a YAML file path")
      ->capture_default_str();
  command->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")
      ->required();
  command->add_option("--fan", options->fan,
                      "Ray fan: uniform (declination x azimuth grid) or equal-solid-angle "
                      "(azimuth count ~ cos(declination)); default: the scenario's grt.fan");
  command
      ->add_option("--weights", options->weights,
                   "normalized: each eigen-ray's Gaussian weights sum to exactly 1; quadrature: "
                   "the raw fan sum W(q) dOmega / (pi C / a), whose error near the vertical "
                   "shows close to a beacon")
      ->capture_default_str();
  command
      ->add_option("--threads", options->threads,
                   "Worker threads (count, >= 1); default: every hardware thread. Results do "
                   "not depend on it")
      ->check(CLI::Range(1, 1024));
  command->callback([options] { run_compare(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("compare-models", setup_compare_models_command);

}  // namespace lblcheck::cli
