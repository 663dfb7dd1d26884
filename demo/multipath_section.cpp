#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "demo/internal/demo_sections.h"
#include "replies/direct_map_report.h"
#include "replies/paper_figures.h"
#include "replies/trigger_study.h"
#include "reports/plot.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

namespace {

// Coarse enough that ray tracing the site (every reflection sequence before
// the trigger, above the bound) takes seconds, fine enough to draw its edges.
constexpr double kSiteSpacing_m = 2.0;

std::string percent(double fraction) {
  return fmt(100.0 * fraction) + " %";
}

}  // namespace

void multipath_section(const SectionContext& c) {
  const Scenario site = load_scenario("builtin:sloping_thermocline");
  c.progress("multipath outliers on a sloping site with a thermocline (GRT, " +
             fmt(kSiteSpacing_m) + " m)...");
  const auto t0 = std::chrono::steady_clock::now();
  TriggerStudyOptions to;
  to.model = "grt";
  to.spacing_m = kSiteSpacing_m;
  to.threads = c.options.threads;
  to.direct_map = true;
  const TriggerStudyResult study = run_trigger_study(site, to);
  const fs::path dir = c.dir / "multipath";
  ensure_directory(dir);
  write_direct_map_csv(site, to, study, dir / "direct_map.csv");
  c.progress("multipath map: " +
             fmt(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) +
             " s");

  reports::HtmlPage& page = c.page;
  page.heading("Multipath outliers on a sloping site");
  page.paragraph(
      "The paper's future work: sound speed that varies with depth, and bathymetry. Here a site "
      "of the same 100 m square (built-in scenario builtin:sloping_thermocline) has a "
      "thermocline (1530 m/s down to 15 m, 1490 m/s from 25 m) over a bottom deepening from 30 "
      "to 47 m, timed by Gaussian ray tracing with rays reflected off the tilted bottom in 3-D. "
      "For each beacon and trigger level, each node of a " +
      fmt(kSiteSpacing_m) +
      " m grid at the vehicle's depth is: direct (the direct path triggers), out-triggered (a "
      "direct ray exists but a bounced arrival triggers first: a range too long, the multipath "
      "outlier that breaks estimators), missed (nothing reaches the level) or shadowed (no "
      "direct ray reaches the node at all). Bounds: the paper's R Q / r_max = " +
      fmt(study.level_bound) + " V for this square.");
  std::vector<std::vector<std::string>> rows;
  const TriggerStudyCell* worst = nullptr;
  double worst_share = -1.0;
  for (const TriggerStudyCell& cell : study.cells) {
    const DirectStatusShares s = direct_status_shares(study, cell);
    rows.push_back({fmt(cell.level), cell.beacon_id, percent(s.direct), percent(s.out_triggered),
                    percent(s.missed), percent(s.shadowed), fmt(cell.max_range_error_m)});
    if (s.out_triggered > worst_share) {
      worst_share = s.out_triggered;
      worst = &cell;
    }
  }
  page.table({"trigger (V)", "beacon", "direct", "out-triggered", "missed", "shadowed",
              "max range error (m)"},
             rows, "The direct path's fate per trigger level and beacon, share of grid nodes");
  if (study.cells.empty()) return;
  const double top_level = study.cells.back().level;
  for (const TriggerStudyCell& cell : study.cells) {
    if (cell.level != top_level) continue;
    const fs::path png = dir / ("direct_map_" + file_name_part(fmt(cell.level)) + "_" +
                                file_name_part(cell.beacon_id) + ".png");
    reports::render_heatmap(direct_status_map(study, cell, site.beacons), png);
    page.figure(png, "Trigger " + fmt(cell.level) + " V, beacon " + cell.beacon_id +
                         ": where its direct path triggers, is out-triggered by a bounce, is "
                         "missed or is shadowed.");
  }
  if (worst != nullptr && worst_share > 0.0) {
    const fs::path png = dir / ("range_error_" + file_name_part(fmt(worst->level)) + "_" +
                                file_name_part(worst->beacon_id) + ".png");
    reports::render_heatmap(trigger_range_error_map(study, *worst, site.beacons), png);
    page.figure(png, "Trigger " + fmt(worst->level) + " V, beacon " + worst->beacon_id +
                         " (the most out-triggered): reply range minus true range, the outlier "
                         "an estimator receives where a bounce triggers.");
  }
  page.link("multipath/direct_map.csv",
            "Every level, node and beacon: direct_status, trigger_path, range_error_m "
            "(direct_map.csv)");
}

}  // namespace lblcheck::demo
