#include "diff/diff_report.h"

#include "core/atomic_file.h"
#include "reports/html_page.h"
#include "reports/json_io.h"
#include "reports/junit.h"
#include "reports/number_format.h"
#include "reports/provenance.h"

namespace lblcheck::diff {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string m2(double v) {
  return reports::format_significant(v, 4) + " m^2";
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "-" : out;
}

std::string attribution_name(sweep::Attribution a) {
  return sweep::to_string(a);
}

json side_json(const SweepFolder& f) {
  return {{"dir", f.dir.string()},        {"estimator", f.estimator}, {"scenario", f.scenario},
          {"fingerprint", f.fingerprint}, {"complete", f.complete},   {"cells", f.cells.size()},
          {"provenance", f.provenance}};
}

// The diff's own provenance: this run, and the AFTER side's scenario and
// estimator (the change being judged); each side's own is under "before"
// and "after".
reports::Provenance diff_provenance(const json& after) {
  return reports::this_run_provenance(provenance_field(after, "scenario_fingerprint"),
                                      provenance_field(after, "estimator_name"),
                                      provenance_field(after, "estimator_version"));
}

void write_diff_junit(const fs::path& path, reports::JunitSuite suite, const json& after) {
  std::vector<reports::JunitSuite> suites{std::move(suite)};
  reports::add_provenance_properties(suites, diff_provenance(after));
  reports::write_junit(path, suites, "lblcheck diff");
}

// A side's verdict map, when its report has one (an old or partial run may not).
void add_map(reports::HtmlPage& page, const fs::path& dir, const std::string& caption) {
  const fs::path png = dir / "figures" / "verdict.png";
  if (fs::exists(png)) {
    page.figure(png, caption);
  } else {
    page.paragraph(caption + ": no figures/verdict.png in " + dir.string());
  }
}

std::string change_summary(const RegionChange& c) {
  switch (c.status) {
    case RegionStatus::kNew:
      return "new failure region of " + m2(c.area_after_m2);
    case RegionStatus::kGrown:
      return "grew by " + m2(c.new_area_m2) + " (IoU " + reports::format_significant(c.iou, 3) +
             ")";
    case RegionStatus::kWorse:
      return "a more severe verdict on " + m2(c.worse_m2) + " of it";
    case RegionStatus::kShrunk:
      return "shrank from " + m2(c.area_before_m2) + " to " + m2(c.area_after_m2);
    case RegionStatus::kSame:
      return "unchanged";
    case RegionStatus::kFixed:
      return "fixed: " + m2(c.area_before_m2) + " no longer fails";
  }
  return {};
}

}  // namespace

json sweep_diff_json(const SweepFolder& before, const SweepFolder& after, const SweepDiff& d) {
  json changes = json::array();
  for (const RegionChange& c : d.changes) {
    changes.push_back({{"status", to_string(c.status)},
                       {"attribution", attribution_name(c.attribution)},
                       {"before", c.before},
                       {"after", c.after.empty() ? json(nullptr) : json(c.after)},
                       {"area_before_m2", c.area_before_m2},
                       {"area_after_m2", c.area_after_m2},
                       {"shared_m2", c.shared_m2},
                       {"new_area_m2", c.new_area_m2},
                       {"worse_m2", c.worse_m2},
                       {"iou", c.iou},
                       {"centroid_m", c.centroid_m},
                       {"bbox_m", c.bbox_m}});
  }
  json counts;
  for (RegionStatus s : {RegionStatus::kNew, RegionStatus::kGrown, RegionStatus::kWorse,
                         RegionStatus::kShrunk, RegionStatus::kSame, RegionStatus::kFixed})
    counts[to_string(s)] = d.count(s);
  return {{"kind", "sweep"},
          {reports::kProvenanceKey, reports::provenance_json(diff_provenance(after.provenance))},
          {"before", side_json(before)},
          {"after", side_json(after)},
          {"counts", counts},
          {"regions", changes},
          {"anything_new", d.anything_new()}};
}

json fuzz_diff_json(const FuzzFolder& before, const FuzzFolder& after, const FuzzDiff& d) {
  const auto side = [](const FuzzFolder& f) {
    return json{{"dir", f.dir.string()},
                {"estimator", f.estimator},
                {"cases", f.cases},
                {"interrupted", f.interrupted},
                {"provenance", f.provenance}};
  };
  json changes = json::array();
  for (const SignatureChange& c : d.changes) {
    changes.push_back({{"status", c.status},
                       {"signature", c.failure.signature},
                       {"property", c.failure.property},
                       {"finding", c.failure.finding},
                       {"detail", c.failure.detail},
                       {"reproducer", c.failure.reproducer},
                       {"command", c.failure.command}});
  }
  json counts;
  for (const char* s : {"new", "still", "gone"}) counts[s] = d.count(s);
  return {{"kind", "fuzz"},
          {reports::kProvenanceKey, reports::provenance_json(diff_provenance(after.provenance))},
          {"before", side(before)},
          {"after", side(after)},
          {"counts", counts},
          {"signatures", changes},
          {"anything_new", d.anything_new()}};
}

void write_sweep_diff(const fs::path& out_dir, const SweepFolder& before, const SweepFolder& after,
                      const SweepDiff& d) {
  ensure_directory(out_dir);
  reports::write_json(out_dir / "diff.json", sweep_diff_json(before, after, d));

  reports::JunitSuite suite{"diff.regions", "", {}, {}};
  suite.properties = {{"before", before.dir.string()}, {"after", after.dir.string()}};
  for (const RegionChange& c : d.changes) {
    reports::JunitCase t;
    t.classname = "diff.regions." + attribution_name(c.attribution);
    t.name = (c.after.empty() ? joined(c.before) : c.after) + " " + to_string(c.status);
    const bool bad = c.status == RegionStatus::kNew || c.status == RegionStatus::kGrown ||
                     c.status == RegionStatus::kWorse;
    t.outcome = bad ? reports::JunitOutcome::kFailure : reports::JunitOutcome::kPassed;
    if (bad) {
      t.message = change_summary(c);
      t.type = attribution_name(c.attribution);
    }
    suite.cases.push_back(std::move(t));
  }
  write_diff_junit(out_dir / "junit.xml", std::move(suite), after.provenance);

  reports::HtmlPage page("lblcheck diff: " + before.estimator + " -> " + after.estimator);
  page.paragraph("BEFORE " + before.dir.string() + " (" + before.estimator + ", scenario " +
                 before.scenario + "); AFTER " + after.dir.string() + " (" + after.estimator +
                 ", scenario " + after.scenario + ").");
  if (!before.complete || !after.complete)
    page.paragraph(
        "One of the sweeps did not finish (interrupted or merged --partial): what it "
        "did not compute cannot be compared.");
  page.paragraph(std::to_string(d.count(RegionStatus::kNew)) + " new, " +
                 std::to_string(d.count(RegionStatus::kGrown)) + " grown, " +
                 std::to_string(d.count(RegionStatus::kWorse)) + " worse, " +
                 std::to_string(d.count(RegionStatus::kShrunk)) + " shrunk, " +
                 std::to_string(d.count(RegionStatus::kSame)) + " unchanged, " +
                 std::to_string(d.count(RegionStatus::kFixed)) + " fixed failure regions.");
  std::vector<std::vector<std::string>> rows;
  for (const RegionChange& c : d.changes) {
    rows.push_back({to_string(c.status), attribution_name(c.attribution), joined(c.before),
                    c.after.empty() ? "-" : c.after, m2(c.area_before_m2), m2(c.area_after_m2),
                    reports::format_significant(c.iou, 3),
                    "(" + reports::format_significant(c.centroid_m[0], 4) + ", " +
                        reports::format_significant(c.centroid_m[1], 4) + ")",
                    change_summary(c)});
  }
  page.heading("Failure regions");
  page.table({"status", "attribution", "before", "after", "area before", "area after", "IoU",
              "centroid (m)", "change"},
             rows, "Regions matched by the area their leaves share, within one attribution");
  page.heading("Verdict maps");
  add_map(page, before.dir, "BEFORE: " + before.estimator);
  add_map(page, after.dir, "AFTER: " + after.estimator);
  page.write(out_dir / "index.html");
}

void write_fuzz_diff(const fs::path& out_dir, const FuzzFolder& before, const FuzzFolder& after,
                     const FuzzDiff& d) {
  ensure_directory(out_dir);
  reports::write_json(out_dir / "diff.json", fuzz_diff_json(before, after, d));
  reports::JunitSuite suite{"diff.signatures", "", {}, {}};
  for (const SignatureChange& c : d.changes) {
    reports::JunitCase t;
    t.classname = "diff.signatures." + c.failure.property;
    t.name = c.failure.signature + " " + c.status;
    if (c.status == "new") {
      t.outcome = reports::JunitOutcome::kFailure;
      t.message = c.failure.detail;
      t.type = c.failure.finding;
      t.details = c.failure.command;
    }
    suite.cases.push_back(std::move(t));
  }
  write_diff_junit(out_dir / "junit.xml", std::move(suite), after.provenance);
  reports::HtmlPage page("lblcheck diff: " + before.estimator + " -> " + after.estimator);
  page.paragraph("BEFORE " + before.dir.string() + " (" + std::to_string(before.cases) +
                 " cases); AFTER " + after.dir.string() + " (" + std::to_string(after.cases) +
                 " cases). Runs with different seeds or budgets find different failures: "
                 "compare runs of one seed and --max-cases.");
  std::vector<std::vector<std::string>> rows;
  for (const SignatureChange& c : d.changes)
    rows.push_back({c.status, c.failure.signature, c.failure.detail, c.failure.command});
  page.heading("Failure signatures");
  page.table({"status", "signature", "detail", "replay"}, rows);
  page.write(out_dir / "index.html");
}

}  // namespace lblcheck::diff
