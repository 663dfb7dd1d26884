// index.html and its heatmaps. Leaves of several refinement levels are
// rasterised onto one display lattice (the finest level present, capped at
// kMaxDisplayCells per axis) by looking up the leaf under each pixel centre.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/atomic_file.h"
#include "core/nan.h"
#include "reports/html_page.h"
#include "reports/plot.h"
#include "sweep/internal/reproducer.h"
#include "sweep/leaf_index.h"
#include "sweep/report.h"

namespace lblcheck::sweep {

namespace {

constexpr int64_t kMaxDisplayCells = 600;

struct Raster {
  int nx = 0, ny = 0;
  std::vector<int64_t> cell;  // row-major [iy * nx + ix] -> index into cells, -1 none
};

Raster rasterise(const SweepGrid& grid, const std::vector<CellResult>& cells) {
  int finest = 0;
  for (const CellResult& c : cells) finest = std::max(finest, c.key.level);
  LeafIndex leaves(grid);
  for (size_t i = 0; i < cells.size(); ++i) leaves.set(cells[i].key, static_cast<int64_t>(i));
  Raster r;
  r.nx =
      static_cast<int>(std::min(grid.nx_at(finest), std::max<int64_t>(grid.nx, kMaxDisplayCells)));
  r.ny =
      static_cast<int>(std::min(grid.ny_at(finest), std::max<int64_t>(grid.ny, kMaxDisplayCells)));
  r.cell.assign(static_cast<size_t>(r.nx) * r.ny, -1);
  const double fdx = grid.dx_at(finest), fdy = grid.dy_at(finest);
  for (int iy = 0; iy < r.ny; ++iy) {
    const double y = grid.y0_m + (iy + 0.5) * (grid.y1_m - grid.y0_m) / r.ny;
    const auto fy = static_cast<int64_t>(std::floor((y - grid.y0_m) / fdy));
    for (int ix = 0; ix < r.nx; ++ix) {
      const double x = grid.x0_m + (ix + 0.5) * (grid.x1_m - grid.x0_m) / r.nx;
      const auto fx = static_cast<int64_t>(std::floor((x - grid.x0_m) / fdx));
      r.cell[static_cast<size_t>(iy) * r.nx + ix] = leaves.containing({finest, fx, fy});
    }
  }
  return r;
}

std::vector<reports::Series> overlays(const SweepReportInputs& in) {
  std::vector<reports::Series> out;
  reports::Series beacons{"beacons", {}, {}, reports::SeriesStyle::kCircles, -1};
  for (const Beacon& b : in.scenario.beacons) {
    beacons.x.push_back(b.pos_end_m.x());
    beacons.y.push_back(b.pos_end_m.y());
  }
  out.push_back(beacons);
  const size_t shown = std::min<size_t>(in.regions.size(), 12);  // legend stays readable
  for (size_t i = 0; i < shown; ++i) {
    // The true outline of the region's cells, segments separated by NaN breaks.
    reports::Series outline{in.regions[i].name(), {}, {}, reports::SeriesStyle::kLine, -1};
    for (const auto& seg : region_outline(in.result.grid, in.result.cells, in.regions[i])) {
      outline.x.insert(outline.x.end(), {seg[0], seg[2], kNaN});
      outline.y.insert(outline.y.end(), {seg[1], seg[3], kNaN});
    }
    out.push_back(std::move(outline));
  }
  return out;
}

template <typename Value>
reports::Heatmap heatmap(const SweepReportInputs& in, const Raster& raster,
                         const std::vector<reports::Series>& overlays, const std::string& title,
                         const std::string& bar, Value&& value) {
  reports::Heatmap h;
  h.title = title;
  h.colourbar_label = bar;
  const SweepGrid& g = in.result.grid;
  h.x0 = g.x0_m, h.y0 = g.y0_m, h.x1 = g.x1_m, h.y1 = g.y1_m;
  h.nx = raster.nx, h.ny = raster.ny;
  h.values.resize(raster.cell.size());
  for (size_t i = 0; i < raster.cell.size(); ++i) {
    h.values[i] =
        raster.cell[i] < 0 ? kNaN : value(in.result.cells[static_cast<size_t>(raster.cell[i])]);
  }
  h.overlays = overlays;
  return h;
}

// Exact-time errors of a correct solver are ~1e-10 m: shown at the floor of
// the log scale rather than off it.
constexpr double kErrorFloorM = 1e-6;

double floored_error(double err_m) {
  return std::isfinite(err_m) ? std::max(err_m, kErrorFloorM) : kNaN;
}

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace

void write_html_report(const std::filesystem::path& dir, const SweepReportInputs& in,
                       const nlohmann::json& regions) {
  const std::filesystem::path figures = dir / "figures";
  ensure_directory(figures);
  const Raster raster = rasterise(in.result.grid, in.result.cells);
  const std::vector<reports::Series> marks = overlays(in);

  // Each map is drawn as soon as it is filled: one raster of values at a
  // time, not four (80 MB each for 10^7 cells).
  {
    reports::Heatmap verdict =
        heatmap(in, raster, marks, "Verdict per cell", "verdict",
                [](const CellResult& c) { return static_cast<double>(c.verdict); });
    verdict.palette = reports::Palette::kCategorical;
    for (int v = 0; v < kVerdictCount; ++v)
      verdict.category_labels.push_back(to_string(static_cast<Verdict>(v)));
    verdict.v_min = 0;
    verdict.v_max = kVerdictCount - 1;
    reports::render_heatmap(verdict, figures / "verdict.png");
  }
  {
    reports::Heatmap est =
        heatmap(in, raster, marks, "Estimator horizontal error", "error (m, log)",
                [](const CellResult& c) { return floored_error(c.err_m); });
    est.log_scale = true;
    est.floor = kErrorFloorM;
    reports::render_heatmap(est, figures / "estimator_error.png");
  }
  {
    reports::Heatmap oracle =
        heatmap(in, raster, marks, "Oracle horizontal error", "error (m, log)",
                [](const CellResult& c) { return floored_error(c.oracle_err_m); });
    oracle.log_scale = true;
    oracle.floor = kErrorFloorM;
    reports::render_heatmap(oracle, figures / "oracle_error.png");
  }
  reports::render_heatmap(heatmap(in, raster, marks, "Oracle HDOP", "HDOP",
                                  [](const CellResult& c) { return std::min(c.hdop, 20.0); }),
                          figures / "hdop.png");

  const SweepResult& r = in.result;
  size_t failing = 0;
  for (const CellResult& c : r.cells) failing += c.failing();
  reports::HtmlPage page("lblcheck sweep: " + in.estimator.spec + " on " + in.scenario.name);
  page.paragraph(
      "Declared capabilities: " + r.capabilities + ". Reply times: " + r.times_description +
      "; vehicle depth " + fmt(in.scenario.grid.depth_m) + " m" +
      (in.options.give_depth ? " (given to the estimator)" : " (not given)") +
      "; timing noise sigma " + fmt(in.options.tolerance.noise_sigma_s) + " s (seed " +
      std::to_string(in.options.seed) + "); base cells " + std::to_string(r.grid.nx) + " x " +
      std::to_string(r.grid.ny) + " of " + fmt(r.grid.dx_m) + " x " + fmt(r.grid.dy_m) +
      " m, refined up to " + std::to_string(r.grid.max_level) + " levels (3 x 3 splits)." +
      (in.options.velocity_end_mps.isZero(0.0)
           ? std::string()
           : " The vehicle moves at (" + fmt(in.options.velocity_end_mps.x()) + ", " +
                 fmt(in.options.velocity_end_mps.y()) +
                 ") m/s east, north while the replies are timed; the truth is its reference "
                 "point when the interrogation leaves, and the oracle solves with the motion."));
  page.paragraph(std::to_string(r.cells.size()) + " cells, " + std::to_string(failing) +
                 " failing, " + std::to_string(in.regions.size()) + " regions." +
                 (r.complete ? "" : " The sweep is INCOMPLETE: rerun with --resume."));
  if (r.create_failure) {
    page.paragraph(
        "RESULT: the estimator could not be created for this scenario's layout, so "
        "every cell is " +
        std::string(to_string(r.create_failure->verdict)) +
        " (ESTIMATOR_DEFECT): " + r.create_failure->reason);
  } else {
    page.paragraph(has_estimator_defect(in.regions)
                       ? "RESULT: the estimator fails where the oracle fixes accurately "
                         "(ESTIMATOR_DEFECT regions below)."
                       : "RESULT: no estimator defect found.");
  }
  for (const ResourceFailure& f : resource_failures(in))
    page.paragraph("RESULT: " + f.signature + ": " + f.detail + " (see Resources).");
  std::vector<std::vector<std::string>> rows;
  for (size_t i = 0; i < in.regions.size(); ++i) {
    const Region& reg = in.regions[i];
    const CellResult& w = r.cells[reg.worst_cell];
    std::string verdicts;
    for (int v = 1; v < kVerdictCount; ++v) {
      if (reg.verdict_counts[v] > 0) {
        verdicts += (verdicts.empty() ? "" : ", ") +
                    std::string(to_string(static_cast<Verdict>(v))) + " " +
                    std::to_string(reg.verdict_counts[v]);
      }
    }
    rows.push_back(
        {reg.name(), to_string(reg.attribution), verdicts,
         "[" + fmt(reg.bbox_m[0], 5) + ", " + fmt(reg.bbox_m[1], 5) + ", " + fmt(reg.bbox_m[2], 5) +
             ", " + fmt(reg.bbox_m[3], 5) + "]",
         fmt(reg.area_m2, 4),
         "(" + fmt(reg.centroid_m[0], 5) + ", " + fmt(reg.centroid_m[1], 5) + ")",
         std::string(to_string(w.verdict)) + " at (" + fmt(w.x_m, 6) + ", " + fmt(w.y_m, 6) + ")",
         regions[i].value("replay_command", "")});
  }
  page.heading("Failure regions");
  if (rows.empty()) {
    page.paragraph("No failing cells.");
  } else {
    page.table({"region", "attribution", "verdicts (cells)", "bbox_m [x0, y0, x1, y1]", "area_m2",
                "centroid_m", "worst cell", "reproduce"},
               rows,
               "Connected failing cells of one attribution, outlined on the maps. Run the "
               "reproduce command in this folder.");
  }
  page.heading("Maps");
  page.figure(figures / "verdict.png", "Verdict per cell; beacons as circles, regions outlined.");
  page.figure(figures / "estimator_error.png",
              "Horizontal error of the estimator under test (blank: no fix).");
  page.figure(figures / "oracle_error.png",
              "Horizontal error of the Ceres oracle on the same pings (the best achievable).");
  page.figure(figures / "hdop.png", "Oracle HDOP (clipped at 20).");
  add_resources_section(page, in);
  page.heading("Files");
  page.link("cells.csv", "cells.csv: every cell");
  page.link("regions.json", "regions.json: the regions and their reproducers");
  page.link("summary.json", "summary.json: counts and settings");
  page.link("junit.xml", "junit.xml: a test case per region and per check");
  page.write(dir / "index.html");
}

}  // namespace lblcheck::sweep
