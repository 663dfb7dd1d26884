#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/option_problem.h"
#include "demo/internal/demo_sections.h"
#include "sweep/regions.h"
#include "sweep/report.h"
#include "sweep/sweep_runner.h"
#include "sweep/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::demo {
namespace {

namespace fs = std::filesystem;

}  // namespace

Vec3 layout_centre_m(const Scenario& scenario) {
  Vec3 sum = Vec3::Zero();
  for (const Beacon& b : scenario.beacons) sum += b.pos_end_m;
  return scenario.beacons.empty() ? sum : Vec3(sum / static_cast<double>(scenario.beacons.size()));
}

bool sweep_section(const SectionContext& c) {
  const Scenario& scenario = c.scenario;
  const DemoOptions& o = c.options;
  reports::HtmlPage& page = c.page;
  c.progress("sweep at " + fmt(o.sweep_spacing_m) + " m spacing (exact times)...");
  sweep::SweepOptions so;
  so.spacing_m = o.sweep_spacing_m;
  so.threads = o.threads;
  if (const std::string why = so.validate(); !why.empty()) {
    // The sweep's fields are the demo's: its spacing is sweep_spacing_m.
    const InputError e = option_problem_error(why);
    throw InputError::option(e.field() == "spacing_m" ? "sweep_spacing_m" : e.field(), e.message());
  }
  const EstimatorSpec est{o.estimator.spec, o.estimator.options.options};
  const sweep::ClientFactory factory = [&] { return o.estimator.open(); };
  const fs::path sdir = c.dir / "sweep";
  ensure_directory(sdir);
  fs::remove(sdir / "cells.partial");
  const sweep::SweepResult result = sweep::run_sweep(scenario, so, factory, o.estimator.spec, {});
  const std::vector<sweep::Region> regions = sweep::find_regions(result.grid, result.cells);
  sweep::write_sweep_report(sdir, sweep::SweepReportInputs{scenario, so, est, result, regions});
  c.progress("sweep: " + std::to_string(result.cells.size()) + " cells, " +
             std::to_string(regions.size()) + " regions, " + fmt(result.elapsed_s) + " s");

  page.heading("Sweep: where the estimator fails");
  page.paragraph(
      "The paper saw missing fixes in the centre of the beacon square (Figures 8 to 10) and showed "
      "(Figure 11) that table and interpolation errors could not explain them. lblcheck swept "
      "every "
      "vehicle position with exact reply times, judged each fix against the oracle and attributed "
      "each failing region.");
  std::vector<std::vector<std::string>> rows;
  bool defect = false;
  const Vec3 centre_m = layout_centre_m(scenario);
  for (const sweep::Region& r : regions) {
    const sweep::CellResult& w = result.cells[r.worst_cell];
    rows.push_back(
        {r.name(), to_string(r.attribution),
         "[" + fmt(r.bbox_m[0]) + ", " + fmt(r.bbox_m[1]) + ", " + fmt(r.bbox_m[2]) + ", " +
             fmt(r.bbox_m[3]) + "]",
         fmt(r.area_m2),
         std::string(to_string(w.verdict)) + " at (" + fmt(w.x_m) + ", " + fmt(w.y_m) + ")",
         "sweep/reproducers/" + r.name() + ".yaml"});
    if (r.attribution == sweep::Attribution::kEstimatorDefect) {
      const bool has_centre = r.bbox_m[0] <= centre_m.x() && centre_m.x() <= r.bbox_m[2] &&
                              r.bbox_m[1] <= centre_m.y() && centre_m.y() <= r.bbox_m[3];
      page.paragraph("lblcheck found an ESTIMATOR_DEFECT region " + r.name() +
                     (has_centre ? " containing the centre (" + fmt(centre_m.x()) + ", " +
                                       fmt(centre_m.y()) + ")"
                                 : "") +
                     ": the oracle fixes there and the estimator does not, so the fault is the "
                     "estimator's. Reproduce it with: lblcheck replay sweep/reproducers/" +
                     r.name() + ".yaml --estimator " + o.estimator.spec);
      defect = true;
    }
  }
  page.table({"region", "attribution", "bbox (m)", "area (m2)", "worst cell", "reproducer"}, rows,
             "Failure regions");
  for (const fs::directory_entry& f : fs::directory_iterator(sdir / "figures")) {
    if (f.path().filename().string().find("verdict") != std::string::npos) {
      page.figure(f.path(), "Verdict per cell of the sweep: the hole in the centre is the defect.");
    }
  }
  page.link("sweep/index.html", "Full sweep report (all heatmaps, cells.csv, regions.json)");
  return defect;
}

}  // namespace lblcheck::demo
