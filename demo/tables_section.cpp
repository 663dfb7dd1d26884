#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "demo/internal/demo_sections.h"
#include "replies/interp_error.h"
#include "replies/paper_figures.h"
#include "replies/reply_table.h"
#include "replies/reply_table_csv.h"
#include "replies/trigger_study.h"
#include "reports/plot.h"
#include "reports/provenance.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

namespace {

// The paper's Figure 11: the error bilinear interpolation alone makes, from
// an exact table (distance / c) at the demo's spacing.
void interpolation_section(const SectionContext& c) {
  c.progress("interpolation error (Figure 11)...");
  TableBuildOptions tb;
  tb.model = "exact";
  tb.spacing_m = c.options.table_spacing_m;
  tb.threads = c.options.threads;
  const ReplyTable table = build_reply_table(c.scenario, tb);
  constexpr int kRefine = 10;
  const InterpErrorResult result = interpolation_error(table, kRefine, c.options.threads);
  ensure_directory(c.dir / "interp_error");
  c.page.heading("Interpolation error (Figure 11)");
  double worst_m = 0.0;
  for (const InterpErrorMap& map : result.beacons)
    worst_m = std::max(worst_m, map.max_abs_error_s * result.sound_speed_mps);
  c.page.paragraph(
      "The error of the paper's bilinear interpolation in a reply-time table, against the exact "
      "range, on a grid " +
      std::to_string(kRefine) + " times finer than the " + fmt(c.options.table_spacing_m) +
      " m table: at most " + fmt(worst_m) +
      " m, in the cells touching each beacon (the range's curvature is 1/r), and too small "
      "elsewhere to explain the failures at the centre, as the paper found.");
  for (const InterpErrorMap& map : result.beacons) {
    const fs::path png =
        c.dir / "interp_error" / ("interp_error_" + file_name_part(map.beacon.id) + ".png");
    reports::render_heatmap(interp_error_map(result, map, table), png);
    c.page.figure(png, "Beacon " + map.beacon.id + ": interpolated minus exact range (m).");
  }
}

}  // namespace

void tables_section(const SectionContext& c) {
  const Scenario& scenario = c.scenario;
  const DemoOptions& o = c.options;
  const fs::path& dir = c.dir;
  reports::HtmlPage& page = c.page;
  c.progress("trigger study (image model, " + fmt(o.table_spacing_m) + " m)...");
  TriggerStudyOptions to;
  to.model = "image";
  to.spacing_m = o.table_spacing_m;
  to.threads = o.threads;
  const TriggerStudyResult study = run_trigger_study(scenario, to);
  page.heading("Trigger study");
  page.paragraph("The paper bounds the trigger level by R Q / r_max = " + fmt(study.level_bound) +
                 " V (r_max = " + fmt(study.r_max_m) +
                 " m): above it the far beacons' direct path may not trigger and a later arrival "
                 "gives a reply time, hence a range, too long.");
  std::vector<std::vector<std::string>> rows;
  for (const TriggerStudyCell& c : study.cells) {
    rows.push_back({fmt(c.level), c.beacon_id, fmt(c.direct_fraction), fmt(c.later_fraction),
                    fmt(c.none_fraction), fmt(c.max_range_error_m)});
  }
  page.table({"trigger (V)", "beacon", "direct", "later arrival", "none", "max range error (m)"},
             rows, "Share of table nodes per trigger outcome");
  ensure_directory(dir / "trigger_study");
  for (const TriggerStudyCell& cell : study.cells) {
    const fs::path png = dir / "trigger_study" /
                         ("range_error_" + file_name_part(fmt(cell.level)) + "_" +
                          file_name_part(cell.beacon_id) + ".png");
    reports::render_heatmap(trigger_range_error_map(study, cell, scenario.beacons), png);
    page.figure(png, "Trigger " + fmt(cell.level) + " V, beacon " + cell.beacon_id +
                         ": reply range minus true range where a later arrival triggered "
                         "(0 where the direct path did, blank where nothing did).");
  }
  interpolation_section(c);

  page.heading("Missions with reply-time tables (Figures 8 to 10)");
  ensure_directory(dir / "tables");
  for (const double level : scenario.trigger_levels) {
    c.progress("table at trigger " + fmt(level) + " V...");
    TableBuildOptions tb;
    tb.model = "image";
    tb.trigger_level = level;
    tb.spacing_m = o.table_spacing_m;
    tb.threads = o.threads;
    const fs::path csv = dir / "tables" / ("table_" + fmt(level) + ".csv");
    write_reply_table(build_reply_table(scenario, tb), csv,
                      reports::this_run_provenance(scenario_fingerprint(scenario)));
    page.link("tables/" + csv.filename().string(), "Reply-time table at " + fmt(level) + " V");
    mission_section(c, "table:" + csv.string(), "mission-table-" + fmt(level),
                    "The lawnmower mission with reply times interpolated bilinearly from the "
                    "image-method table at trigger level " +
                        fmt(level) + " V, as in the paper's Figures 8 to 10.");
  }
  if (!scenario.trigger_levels.empty()) {
    // The worst table again, but the vehicle now steers from its fixes.
    const double level = scenario.trigger_levels.back();
    const fs::path csv = dir / "tables" / ("table_" + fmt(level) + ".csv");
    page.heading("Closed loop: navigation errors change the path");
    mission_section(c, "table:" + csv.string(), "mission-table-" + fmt(level) + "-closed",
                    "The same mission with the " + fmt(level) +
                        " V table, flown in closed loop: the vehicle steers from its navigation "
                        "estimate (the last fix, carried forward by dead reckoning), not from "
                        "its true position, so wrong ranges bend the path as they would at sea. "
                        "Compare the open-loop mission with the same table above.",
                    sim::LoopMode::kClosed);
  }
}

}  // namespace lblcheck::demo
