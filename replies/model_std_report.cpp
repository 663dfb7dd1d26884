#include "replies/model_std_report.h"

#include <algorithm>
#include <utility>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "replies/grt_scenario_options.h"
#include "reports/csv_writer.h"
#include "reports/plot.h"

namespace lblcheck {
namespace {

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

}  // namespace

ModelStdReport write_model_std_report(const Scenario& scenario,
                                      const ModelStdReportOptions& options,
                                      const std::filesystem::path& dir) {
  ModelComparisonSetup setup;
  setup.water = scenario.water;
  setup.tone = scenario.signal;
  setup.beacons = scenario.beacons;
  GrtParams params = scenario.grt;
  // An overriding fan is the caller's option; the other constants are the scenario's.
  if (!options.fan.empty()) params.fan = to_string(parse_fan_kind(options.fan, ""));
  setup.grt = grt_options_from(params, scenario.max_bounces, scenario.source + ": grt");
  if (options.weights != "normalized" && options.weights != "quadrature")
    throw InputError::option("weights",
                             "expected normalized or quadrature, got '" + options.weights + "'");
  setup.grt.normalize_weights = options.weights == "normalized";
  setup.threads = options.threads;
  for (int i = 0; i < scenario.grid.size(); ++i)
    setup.receivers_end_m.push_back(scenario.grid.point(i));

  ModelStdReport report;
  report.rows = compare_models(setup);
  report.what = std::string(to_string(setup.grt.fan)) + " fan, " + options.weights;
  const auto worst = std::max_element(
      report.rows.begin(), report.rows.end(),
      [](const ModelStdRow& a, const ModelStdRow& b) { return a.std_rel < b.std_rel; });
  report.worst = static_cast<size_t>(worst - report.rows.begin());

  ensure_directory(dir);
  {
    reports::CsvWriter csv(dir / "model_std.csv",
                           {"receiver", "beacon", "x_m", "y_m", "range_m", "std", "std_rel"});
    for (const ModelStdRow& r : report.rows)
      csv.row({r.receiver, r.beacon, r.x_m, r.y_m, r.range_m, r.std, r.std_rel});
    csv.commit();
  }
  plot_per_receiver(report.rows, scenario, report.what, dir / "model_std.png");
  plot_map(report.rows, scenario, report.what, dir / "model_std_map.png");
  return report;
}

}  // namespace lblcheck
