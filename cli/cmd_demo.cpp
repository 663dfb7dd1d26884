// `lblcheck demo -o DIR`: the paper reproduced end to end with the estimator
// under test (default builtin:paper-like), by calling the libraries: the
// sweep that shows the central hole, a mission with exact times, the trigger
// study, the model comparison (GRT against the image method, Figure 6),
// reply-time tables at the scenario's trigger levels and a mission with each,
// and the worst table flown again in closed loop; one DIR/index.html links
// and explains them all.
// Exit 1 when the sweep finds an ESTIMATOR_DEFECT region (the demo working).
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "acoustics/model_std_report.h"
#include "acoustics/reply_table.h"
#include "acoustics/reply_table_csv.h"
#include "acoustics/trigger_study.h"
#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "reports/html_page.h"
#include "scenarios/scenario.h"
#include "sim/mission_files.h"
#include "sim/mission_report.h"
#include "sweep/regions.h"
#include "sweep/report.h"
#include "sweep/sweep_runner.h"
#include "sweep/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::cli {
namespace {

namespace fs = std::filesystem;

struct DemoOptions {
  std::string scenario;
  EstimatorFlags estimator;
  RunControl run;  // threads, and the progress lines ("demo: ...")
  double sweep_spacing_m = 2.0;
  double table_spacing_m = 5.0;
  std::string output_dir;
  EstimatorUnderTest resolved;  // from `estimator`, once the command runs
};

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

// The sweep section; returns whether an ESTIMATOR_DEFECT region was found.
bool demo_sweep(const Scenario& scenario, const DemoOptions& o, const fs::path& dir,
                reports::HtmlPage& page) {
  o.run.progress("sweep at " + fmt(o.sweep_spacing_m) + " m spacing (exact times)...");
  sweep::SweepOptions so;
  so.spacing_m = o.sweep_spacing_m;
  so.threads = o.run.threads;
  if (const std::string why = so.validate(); !why.empty())
    throw InputError("--sweep-spacing-m", why);
  const EstimatorSpec est{o.resolved.spec, o.resolved.options.options};
  const sweep::ClientFactory factory = [&] { return o.resolved.open(); };
  const fs::path sdir = dir / "sweep";
  ensure_directory(sdir);
  fs::remove(sdir / "cells.partial");
  const sweep::SweepResult result = sweep::run_sweep(scenario, so, factory, o.resolved.spec, {});
  const std::vector<sweep::Region> regions = sweep::find_regions(result.grid, result.cells);
  sweep::write_sweep_report(sdir, sweep::SweepReportInputs{scenario, so, est, result, regions});
  o.run.progress("sweep: " + std::to_string(result.cells.size()) + " cells, " +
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
      const bool has_centre =
          r.bbox_m[0] <= 50 && 50 <= r.bbox_m[2] && r.bbox_m[1] <= 50 && 50 <= r.bbox_m[3];
      page.paragraph("lblcheck found an ESTIMATOR_DEFECT region " + r.name() +
                     (has_centre ? " containing the centre (50, 50)" : "") +
                     ": the oracle fixes there and the estimator does not, so the fault is the "
                     "estimator's. Reproduce it with: lblcheck replay sweep/reproducers/" +
                     r.name() + ".yaml --estimator " + o.resolved.spec);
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

void mission_section(const Scenario& scenario, const DemoOptions& o, const std::string& times,
                     const fs::path& dir, const std::string& name, const std::string& what,
                     reports::HtmlPage& page, sim::LoopMode loop = sim::LoopMode::kOpen) {
  o.run.progress("mission " + name + " (" + times + " times)...");
  sim::MissionOptions mo;
  mo.times = times;
  mo.loop = loop;
  const sim::MissionResult r =
      sim::fly_mission_to_dir(scenario, mo, o.resolved.spec, o.resolved.options, dir / name);
  const sim::MissionStats s = sim::mission_stats(r.pings);
  o.run.progress("mission " + name + ": " + std::to_string(s.fixes) + "/" +
                 std::to_string(s.pings) + " fixes, RMS error " + fmt(s.error_rms_m) + " m");
  page.heading("Mission: " + name, 3);
  const size_t gaps = sim::missing_intervals(r.pings).size();
  page.paragraph(what + " Fix rate " + fmt(s.fix_rate) + " (" + std::to_string(s.fixes) + " of " +
                 std::to_string(s.pings) + " pings), error RMS " + fmt(s.error_rms_m) + " m, max " +
                 fmt(s.error_max_m) + " m; " + std::to_string(gaps) +
                 (gaps == 1 ? " stretch" : " stretches") +
                 " without a fix; away from the turns the true path keeps within " +
                 fmt(sim::max_cross_track_m(r, sim::line_keeping_margin_m(*scenario.mission, mo))) +
                 " m of its lane.");
  page.figure(dir / name / "trajectory.png",
              "True path (line), fixes (dots), beacons (circles), pings without a fix (crosses).");
  page.link(name + "/pings.csv", name + ": every ping (pings.csv)");
  page.link(name + "/summary.json", name + ": summary.json");
}

// The model comparison (the paper's Figure 6) into DIR/models/.
void demo_models(const Scenario& scenario, const DemoOptions& o, const fs::path& dir,
                 reports::HtmlPage& page) {
  o.run.progress("model comparison (GRT vs image method)...");
  const auto t0 = std::chrono::steady_clock::now();
  ModelStdReportOptions mo;
  mo.threads = o.run.threads;
  const ModelStdReport report = write_model_std_report(scenario, mo, dir / "models");
  const ModelStdRow& w = report.worst_row();
  const std::string& beacon_id = scenario.beacons[static_cast<size_t>(w.beacon - 1)].id;
  o.run.progress("model comparison: " + std::to_string(report.rows.size()) +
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

void demo_tables(const Scenario& scenario, const DemoOptions& o, const fs::path& dir,
                 reports::HtmlPage& page) {
  o.run.progress("trigger study (image model, " + fmt(o.table_spacing_m) + " m)...");
  TriggerStudyOptions to;
  to.model = "image";
  to.spacing_m = o.table_spacing_m;
  to.threads = o.run.threads;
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
    o.run.progress("table at trigger " + fmt(level) + " V...");
    TableBuildOptions tb;
    tb.model = "image";
    tb.trigger_level = level;
    tb.spacing_m = o.table_spacing_m;
    tb.threads = o.run.threads;
    const fs::path csv = dir / "tables" / ("table_" + fmt(level) + ".csv");
    write_reply_table(build_reply_table(scenario, tb), csv);
    page.link("tables/" + csv.filename().string(), "Reply-time table at " + fmt(level) + " V");
    mission_section(scenario, o, "table:" + csv.string(), dir, "mission-table-" + fmt(level),
                    "The lawnmower mission with reply times interpolated bilinearly from the "
                    "image-method table at trigger level " +
                        fmt(level) + " V, as in the paper's Figures 8 to 10.",
                    page);
  }
  if (!scenario.trigger_levels.empty()) {
    // The worst table again, but the vehicle now steers from its fixes.
    const double level = scenario.trigger_levels.back();
    const fs::path csv = dir / "tables" / ("table_" + fmt(level) + ".csv");
    page.heading("Closed loop: navigation errors change the path");
    mission_section(scenario, o, "table:" + csv.string(), dir,
                    "mission-table-" + fmt(level) + "-closed",
                    "The same mission with the " + fmt(level) +
                        " V table, flown in closed loop: the vehicle steers from its navigation "
                        "estimate (the last fix, carried forward by dead reckoning), not from "
                        "its true position, so wrong ranges bend the path as they would at sea. "
                        "Compare the open-loop mission with the same table above.",
                    page, sim::LoopMode::kClosed);
  }
}

void run(DemoOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  o.run.on_progress = [](const std::string& line) { std::cout << "demo: " << line << std::endl; };
  // The seed every estimator gets by default: the demo has no --seed.
  o.resolved = resolve_estimator(o.estimator, {}, EstimatorOptions{}.seed);
  const Scenario scenario = load_scenario(o.scenario);
  if (!scenario.mission)
    throw InputError(scenario.source, "mission", "the scenario has no mission");
  const fs::path dir = o.output_dir;
  ensure_directory(dir);
  reports::HtmlPage page("lblcheck demo: " + scenario.name + " with " + o.resolved.spec);
  page.paragraph(
      "This page reproduces the paper (An assessment of AUV navigation performance using long "
      "baseline acoustic modeling and simulation) with the estimator under test " +
      o.resolved.spec + ". Each section says what the paper found and what lblcheck found.");
  const bool defect = demo_sweep(scenario, o, dir, page);

  page.heading("HIL missions");
  mission_section(scenario, o, "exact", dir, "mission-exact",
                  "The lawnmower mission with exact reply times (distance / c): no table or "
                  "interpolation error at all, yet fixes are still missing where the central "
                  "lane crosses the hole, as in the paper's Figure 12.",
                  page);
  std::vector<std::string> left_out;
  try {
    demo_models(scenario, o, dir, page);
  } catch (const InputError& e) {
    left_out.push_back(std::string("model comparison (GRT vs image method, Figure 6): ") +
                       e.what());
    o.run.progress(std::string("model comparison left out: ") + e.what());
  }
  try {
    demo_tables(scenario, o, dir, page);
  } catch (const InputError& e) {
    left_out.push_back(std::string("trigger study / tables: ") + e.what());
    o.run.progress(std::string("tables left out: ") + e.what());
  }
  if (!left_out.empty()) {
    page.heading("Not in this demo");
    page.list(left_out);
  }
  page.write(dir / "index.html");
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.run.progress("done in " + fmt(elapsed_s) + " s: " + (dir / "index.html").string());
  if (defect) o.run.progress("ESTIMATOR_DEFECT region found (exit 1)");
  set_exit_code(defect ? kExitFailures : kExitOk);
}

void setup_demo(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Reproduce the paper end to end: the sweep that shows the central hole, a mission with "
      "exact times, the trigger study, the model comparison (GRT vs image method, Figure 6) in "
      "DIR/models/, reply-time tables at the scenario's trigger levels and a mission with each, "
      "the worst table again in closed loop; DIR/index.html links them all. Exit 1 when an "
      "ESTIMATOR_DEFECT region "
      "is found.");
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper);
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kPaperLike);
  cmd->add_option("--sweep-spacing-m", o->sweep_spacing_m, "sweep base grid spacing (m)")
      ->capture_default_str();
  cmd->add_option("--table-spacing-m", o->table_spacing_m,
                  "reply-time table spacing (m); must divide the receiver area")
      ->capture_default_str();
  add_run_control_options(*cmd, o->run);
  cmd->add_option("-o,--output", o->output_dir, "output folder")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("demo", setup_demo);

}  // namespace lblcheck::cli
