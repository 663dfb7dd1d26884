#include <chrono>
#include <filesystem>
#include <string>

#include "demo/internal/demo_sections.h"
#include "replies/model_std_report.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

void models_section(const SectionContext& c) {
  const Scenario& scenario = c.scenario;
  const fs::path& dir = c.dir;
  reports::HtmlPage& page = c.page;
  c.progress("model comparison (GRT vs image method)...");
  const auto t0 = std::chrono::steady_clock::now();
  ModelStdReportOptions mo;
  mo.threads = c.options.threads;
  const ModelStdReport report = write_model_std_report(scenario, mo, dir / "models");
  const ModelStdRow& w = report.worst_row();
  const std::string& beacon_id = scenario.beacons[static_cast<size_t>(w.beacon - 1)].id;
  c.progress("model comparison: " + std::to_string(report.rows.size()) +
             " receiver-beacon pairs, max std_rel " + fmt(w.std_rel) + ", " +
             fmt(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) +
             " s");
  page.heading("Model comparison: Gaussian ray tracing vs the image method (Figure 6)");
  page.paragraph(
      "The paper checked its Gaussian ray tracer (GRT), which also works where the sound speed "
      "varies with depth, against the image method in isovelocity water (Figure 6): the standard "
      "deviation of the GRT signal minus the image-method signal over the signal window, for "
      "every receiver of the grid and every beacon. lblcheck compared the two models at the " +
      std::to_string(report.rows.size()) + " receiver-beacon pairs (" + report.what +
      "). The largest std_rel (that std relative to the RMS of the image-method signal) is " +
      fmt(w.std_rel) + ", at receiver " + std::to_string(w.receiver) + " (" + fmt(w.x_m) + ", " +
      fmt(w.y_m) + ") from beacon " + std::to_string(w.beacon) + " (" + beacon_id + "), " +
      fmt(w.range_m) + " m away.");
  page.figure(dir / "models" / "model_std.png",
              "Std of the GRT minus image-method signal (V) per receiver number (numbered "
              "column-wise from the lower-left), one line per beacon, as in the paper's Figure 6.");
  page.figure(dir / "models" / "model_std_map.png",
              "Worst std_rel over the beacons at each receiver of the grid (log colour scale); "
              "circles are the beacons.");
  page.link("models/model_std.csv",
            "Every receiver-beacon pair: receiver, beacon, x_m, y_m, range_m, std (V), std_rel "
            "(model_std.csv)");
  page.link("models/model_std.png", "Figure 6: std per receiver number (model_std.png)");
  page.link("models/model_std_map.png", "Worst std_rel over the square (model_std_map.png)");
}

}  // namespace lblcheck::demo
