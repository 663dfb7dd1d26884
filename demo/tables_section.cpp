#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "demo/internal/demo_sections.h"
#include "replies/reply_table.h"
#include "replies/reply_table_csv.h"
#include "replies/trigger_study.h"
#include "reports/provenance.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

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
