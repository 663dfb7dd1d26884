// cells.csv, regions.json (+ reproducers), summary.json and junit.xml.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/atomic_file.h"
#include "reports/json_io.h"
#include "reports/junit.h"
#include "reports/provenance.h"
#include "scenarios/scenario_fingerprint.h"
#include "sweep/internal/reproducer.h"
#include "sweep/report.h"

namespace lblcheck::sweep {

namespace {
nlohmann::json verdict_counts_json(const std::array<int, kVerdictCount>& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (int v = 1; v < kVerdictCount; ++v) {
    if (counts[v] > 0) j[to_string(static_cast<Verdict>(v))] = counts[v];
  }
  return j;
}

std::string region_note(const Region& r, const CellResult& c) {
  return r.name() + " " + to_string(r.attribution) + " " + to_string(c.verdict) + " at (" +
         format_double(c.x_m) + ", " + format_double(c.y_m) + ")";
}
}  // namespace

reports::Provenance sweep_provenance(const SweepReportInputs& in) {
  return reports::this_run_provenance(scenario_fingerprint(in.scenario),
                                      in.result.estimator_identity.name,
                                      in.result.estimator_identity.version);
}

bool has_estimator_defect(const std::vector<Region>& regions) {
  for (const Region& r : regions) {
    if (r.attribution == Attribution::kEstimatorDefect) return true;
  }
  return false;
}

namespace {

// level, ix, iy name the leaf (its size is the base cell's / 3^level), so
// that a later run can be compared leaf by leaf (`lblcheck diff`).
constexpr std::string_view kCellsCsvHeader =
    "x_m,y_m,verdict,attribution,est_x_m,est_y_m,err_m,oracle_err_m,hdop,level,ix,iy\n";

void append_int(std::string& out, int64_t value) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

void append_csv_row(std::string& out, const CellResult& c) {
  append_double(out, c.x_m);
  out += ',';
  append_double(out, c.y_m);
  out += ',';
  out += to_string(c.verdict);
  out += ',';
  out += to_string(c.attribution);
  for (double v : {c.est_x_m, c.est_y_m, c.err_m, c.oracle_err_m, c.hdop}) {
    out += ',';
    if (std::isfinite(v)) append_double(out, v);
  }
  for (int64_t k : {static_cast<int64_t>(c.key.level), c.key.ix, c.key.iy}) {
    out += ',';
    append_int(out, k);
  }
  out += '\n';
}

}  // namespace

std::string cells_csv(const std::vector<CellResult>& cells) {
  std::string out(kCellsCsvHeader);
  out.reserve(out.size() + cells.size() * 96);
  for (const CellResult& c : cells) append_csv_row(out, c);
  return out;
}

void write_cells_csv(const std::filesystem::path& path, const std::vector<CellResult>& cells) {
  constexpr size_t kChunkBytes = size_t{1} << 20;
  AtomicOfstream file(path);
  std::string chunk(kCellsCsvHeader);
  chunk.reserve(kChunkBytes + 256);
  auto write_chunk = [&] {
    file.stream().write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    chunk.clear();
  };
  for (const CellResult& c : cells) {
    append_csv_row(chunk, c);
    if (chunk.size() >= kChunkBytes) write_chunk();
  }
  write_chunk();
  file.commit();
}

nlohmann::json summary_json(const SweepReportInputs& in) {
  const SweepResult& r = in.result;
  std::array<int, kVerdictCount> verdicts{};
  size_t failing = 0;
  for (const CellResult& c : r.cells) {
    ++verdicts[static_cast<int>(c.verdict)];
    failing += c.failing();
  }
  nlohmann::json regions = {{"ESTIMATOR_DEFECT", 0}, {"GEOMETRY_LIMIT", 0}, {"SIGNAL", 0}};
  for (const Region& reg : in.regions)
    regions[to_string(reg.attribution)] = regions[to_string(reg.attribution)].get<int>() + 1;
  nlohmann::json verdict_json = nlohmann::json::object();
  for (int v = 0; v < kVerdictCount; ++v)
    verdict_json[to_string(static_cast<Verdict>(v))] = verdicts[v];
  const auto& g = r.grid;
  nlohmann::json create_failure = nullptr;
  if (r.create_failure)
    create_failure = {{"verdict", to_string(r.create_failure->verdict)},
                      {"reason", r.create_failure->reason}};
  nlohmann::json out = {
      {reports::kProvenanceKey, reports::provenance_json(sweep_provenance(in))},
      {"cells", r.cells.size()},
      {"failing_cells", failing},
      {"regions", regions},
      {"verdicts", verdict_json},
      {"complete", r.complete},
      {"estimator_defect_found", has_estimator_defect(in.regions)},
      {"scenario", in.scenario.name},
      {"estimator", in.estimator.spec},
      {"times", r.times_description},
      {"capabilities", r.capabilities},
      {"trigger_level", r.trigger_level},
      {"area_m", {g.x0_m, g.y0_m, g.x1_m, g.y1_m}},
      {"base_cells", {g.nx, g.ny}},
      {"base_cell_size_m", {g.dx_m, g.dy_m}},
      {"refine_levels", g.max_level},
      {"levels_run", r.levels_run},
      {"depth_m", in.scenario.grid.depth_m},
      {"depth_given", in.options.give_depth},
      {"noise_sigma_s", in.options.tolerance.noise_sigma_s},
      {"seed", in.options.seed},
      {"tolerance",
       {{"floor_m", in.options.tolerance.floor_m}, {"k_sigma", in.options.tolerance.k_sigma}}},
      {"fingerprint", r.fingerprint},
      {"estimator_create_failure", create_failure},
      {"resource_failure_found", !resource_failures(in).empty()},
      {"resources", resources_json(in)},
  };
  // Only when moving, so that a sweep at rest writes what it always did.
  if (!in.options.velocity_end_mps.isZero(0.0)) {
    const Vec3& v = in.options.velocity_end_mps;
    out["velocity_mps"] = {v.x(), v.y()};
  }
  return out;
}

nlohmann::json write_regions_and_reproducers(const std::filesystem::path& dir,
                                             const SweepReportInputs& in) {
  nlohmann::json out = nlohmann::json::array();
  if (!in.regions.empty()) ensure_directory(dir / "reproducers");
  for (const Region& r : in.regions) {
    const CellResult& worst = in.result.cells[r.worst_cell];
    const PingRecord ping = recorded_ping(in.scenario, in.options, worst, region_note(r, worst));
    const std::filesystem::path rel = std::filesystem::path("reproducers") / (r.name() + ".yaml");
    Scenario repro = reproducer_scenario(in.scenario, in.estimator, ping);
    repro.name = in.scenario.name + "-" + r.name();
    write_file_atomic(dir / rel, scenario_to_yaml(repro));
    out.push_back({
        {"id", r.name()},
        {"attribution", to_string(r.attribution)},
        {"verdicts", verdict_counts_json(r.verdict_counts)},
        {"cells", r.cells.size()},
        {"bbox_m", r.bbox_m},
        {"area_m2", r.area_m2},
        {"centroid_m", r.centroid_m},
        {"worst_cell",
         {{"x_m", worst.x_m},
          {"y_m", worst.y_m},
          {"verdict", to_string(worst.verdict)},
          {"err_m", worst.err_m},
          {"oracle_err_m", worst.oracle_err_m},
          {"hdop", worst.hdop}}},
        {"reproducer", rel.generic_string()},
        // Relative to the report folder, so the folder can move (and two
        // identical sweeps write identical files).
        {"replay_command", replay_command(rel, in.estimator, in.options)},
    });
  }
  return out;
}

void write_junit_report(const std::filesystem::path& path, const SweepReportInputs& in) {
  using reports::JunitCase;
  using reports::JunitOutcome;
  reports::JunitSuite regions{"sweep.regions", "", {}, {}};
  regions.properties = {{"estimator", in.estimator.spec},
                        {"scenario", in.scenario.name},
                        {"times", in.result.times_description}};
  for (const Region& r : in.regions) {
    JunitCase c;
    c.name = r.name() + " " + to_string(r.attribution);
    c.classname = "sweep.regions";
    const CellResult& w = in.result.cells[r.worst_cell];
    c.details = "bbox_m [" + format_double(r.bbox_m[0]) + ", " + format_double(r.bbox_m[1]) + ", " +
                format_double(r.bbox_m[2]) + ", " + format_double(r.bbox_m[3]) + "], area " +
                format_double(r.area_m2) + " m2, worst " + to_string(w.verdict) + " at (" +
                format_double(w.x_m) + ", " + format_double(w.y_m) + ")\nreproduce: " +
                replay_command(std::filesystem::path("reproducers") / (r.name() + ".yaml"),
                               in.estimator, in.options);
    if (r.attribution == Attribution::kEstimatorDefect) {
      c.outcome = JunitOutcome::kFailure;
      c.type = "ESTIMATOR_DEFECT";
      c.message = "the estimator fails where the oracle fixes accurately";
    } else {
      // Not the estimator's fault: reported, not failed.
      c.system_out = c.details;
      c.details.clear();
    }
    regions.cases.push_back(std::move(c));
  }
  std::array<int, kVerdictCount> verdicts{};
  for (const CellResult& cell : in.result.cells) ++verdicts[static_cast<int>(cell.verdict)];
  reports::JunitSuite checks{"sweep.checks", "", {}, {}};
  auto check = [&](const std::string& name, bool ok, JunitOutcome bad, const std::string& why) {
    JunitCase c;
    c.name = name;
    c.classname = "sweep.checks";
    if (!ok) {
      c.outcome = bad;
      c.message = why;
    }
    checks.cases.push_back(std::move(c));
  };
  check("sweep_complete", in.result.complete, JunitOutcome::kError,
        "the sweep was interrupted; rerun with --resume");
  check("no_estimator_defect_region", !has_estimator_defect(in.regions), JunitOutcome::kFailure,
        "at least one ESTIMATOR_DEFECT region");
  check(
      "no_crash", verdicts[static_cast<int>(Verdict::kCrash)] == 0, JunitOutcome::kError,
      std::to_string(verdicts[static_cast<int>(Verdict::kCrash)]) + " cells crashed the estimator");
  check("no_sandbox_violation", verdicts[static_cast<int>(Verdict::kSandboxViolation)] == 0,
        JunitOutcome::kError,
        std::to_string(verdicts[static_cast<int>(Verdict::kSandboxViolation)]) +
            " cells where the estimator tried to leave its sandbox");
  check("no_timeout", verdicts[static_cast<int>(Verdict::kTimeout)] == 0, JunitOutcome::kError,
        std::to_string(verdicts[static_cast<int>(Verdict::kTimeout)]) + " cells timed out");
  check(
      "no_invalid_output", verdicts[static_cast<int>(Verdict::kInvalid)] == 0,
      JunitOutcome::kFailure,
      std::to_string(verdicts[static_cast<int>(Verdict::kInvalid)]) + " cells gave invalid output");
  check("no_unflagged_ambiguity", verdicts[static_cast<int>(Verdict::kUnflaggedAmbiguity)] == 0,
        JunitOutcome::kFailure,
        std::to_string(verdicts[static_cast<int>(Verdict::kUnflaggedAmbiguity)]) +
            " cells fixed at the wrong one of two roots without the AMBIGUOUS flag");
  check("estimator_created", !in.result.create_failure, JunitOutcome::kFailure,
        in.result.create_failure ? in.result.create_failure->reason : "");
  const std::vector<ResourceFailure> resources = resource_failures(in);
  for (const auto& [name, verdict] :
       {std::pair<const char*, const char*>{"no_deadline_miss", "DEADLINE_MISS"},
        {"no_leak", "LEAK"}}) {
    std::string why;
    for (const ResourceFailure& f : resources)
      if (f.verdict == verdict) why = f.signature + ": " + f.detail;
    check(name, why.empty(), JunitOutcome::kFailure, why);
  }
  std::vector<reports::JunitSuite> suites{regions, checks};
  reports::add_provenance_properties(suites, sweep_provenance(in));
  reports::write_junit(path, suites, "lblcheck sweep");
}

void write_sweep_report(const std::filesystem::path& dir, const SweepReportInputs& in) {
  ensure_directory(dir);
  write_cells_csv(dir / "cells.csv", in.result.cells);
  const nlohmann::json regions = write_regions_and_reproducers(dir, in);
  reports::write_json(dir / "regions.json", regions);
  reports::write_json(dir / "summary.json", summary_json(in));
  write_junit_report(dir / "junit.xml", in);
  write_html_report(dir, in, regions);
}

}  // namespace lblcheck::sweep
