// cells.csv is read with the fccp CSV reader (by column name, so columns
// added later change nothing here); summary.json with nlohmann-json.
#include "diff/report_folder.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/fccp_csv.h"
#include "reports/json_io.h"
#include "reports/provenance.h"
#include "sweep/verdict.h"

namespace lblcheck::diff {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const json& field(const json& j, const char* key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null())
    throw InputError(file.string(), key, "missing (not a report folder lblcheck wrote?)");
  return j[key];
}

template <typename T>
T get(const json& j, const char* key, const fs::path& file) {
  try {
    return field(j, key, file).get<T>();
  } catch (const json::exception& e) {
    throw InputError(file.string(), key, std::string("wrong type: ") + e.what());
  }
}

sweep::SweepGrid grid_from_summary(const json& s, const fs::path& file) {
  const auto area = get<std::vector<double>>(s, "area_m", file);
  const auto cells = get<std::vector<int>>(s, "base_cells", file);
  const auto size = get<std::vector<double>>(s, "base_cell_size_m", file);
  if (area.size() != 4 || cells.size() != 2 || size.size() != 2)
    throw InputError(file.string(), "area_m", "expected [x0, y0, x1, y1], base_cells [nx, ny]");
  sweep::SweepGrid g;
  g.x0_m = area[0], g.y0_m = area[1], g.x1_m = area[2], g.y1_m = area[3];
  g.nx = cells[0], g.ny = cells[1];
  g.dx_m = size[0], g.dy_m = size[1];
  g.max_level = get<int>(s, "refine_levels", file);
  if (!(g.nx > 0 && g.ny > 0 && g.dx_m > 0 && g.dy_m > 0 && g.max_level >= 0 && g.max_level <= 12))
    throw InputError(file.string(), "base_cells", "an impossible grid");
  return g;
}

std::string at(const fs::path& file, unsigned line) {
  return file.string() + ":" + std::to_string(line);
}

// A base cell from its centre: for tables written without the key columns.
sweep::CellKey base_key(const sweep::SweepGrid& g, double x_m, double y_m) {
  return {0, static_cast<int64_t>(std::floor((x_m - g.x0_m) / g.dx_m)),
          static_cast<int64_t>(std::floor((y_m - g.y0_m) / g.dy_m))};
}

std::vector<sweep::CellResult> read_cells(const fs::path& file, const sweep::SweepGrid& grid) {
  using Reader = io::CSVReader<7, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                               io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>;
  std::vector<sweep::CellResult> out;
  try {
    Reader in(file.string());
    in.read_header(io::ignore_extra_column | io::ignore_missing_column, "x_m", "y_m", "verdict",
                   "attribution", "level", "ix", "iy");
    const bool keyed = in.has_column("level") && in.has_column("ix") && in.has_column("iy");
    if (!in.has_column("x_m") || !in.has_column("y_m") || !in.has_column("verdict") ||
        !in.has_column("attribution"))
      throw InputError(file.string(), "header",
                       "needs the columns x_m, y_m, verdict, attribution (a sweep's cells.csv)");
    if (!keyed && grid.max_level > 0)
      throw InputError(file.string(), "level",
                       "no level, ix, iy columns (written by an older lblcheck) and the sweep was "
                       "refined: run the sweep again with this lblcheck to compare it");
    double x_m = 0, y_m = 0;
    std::string verdict, attribution;
    int level = 0;
    long long ix = 0, iy = 0;
    while (in.read_row(x_m, y_m, verdict, attribution, level, ix, iy)) {
      const unsigned line = in.get_file_line();
      sweep::CellResult c;
      c.x_m = x_m, c.y_m = y_m;
      const std::optional<sweep::Verdict> v = sweep::parse_verdict(verdict);
      if (!v) throw InputError(at(file, line), "verdict", "unknown verdict '" + verdict + "'");
      const std::optional<sweep::Attribution> a = sweep::parse_attribution(attribution);
      if (!a)
        throw InputError(at(file, line), "attribution",
                         "unknown attribution '" + attribution + "'");
      c.verdict = *v, c.attribution = *a;
      c.key = keyed ? sweep::CellKey{level, ix, iy} : base_key(grid, x_m, y_m);
      if (c.key.level < 0 || c.key.level > grid.max_level || !grid.contains(c.key))
        throw InputError(at(file, line), keyed ? "level" : "x_m",
                         "a cell outside the sweep's grid (summary.json)");
      out.push_back(c);
    }
  } catch (const io::error::base& e) {
    throw InputError(file.string(), "cells.csv", e.what());
  }
  return out;
}

}  // namespace

const char* to_string(ReportKind kind) {
  return kind == ReportKind::kSweep ? "sweep" : "fuzz";
}

ReportKind report_kind(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  if (!fs::exists(file))
    throw InputError(dir.string(), "summary.json",
                     "no summary.json: give the folder a sweep, fuzz or merge wrote (-o DIR)");
  const json s = reports::read_json(file);
  if (s.is_object() && s.contains("base_cells") && s.contains("regions")) return ReportKind::kSweep;
  if (s.is_object() && s.contains("failures") && s.contains("cases")) return ReportKind::kFuzz;
  throw InputError(file.string(), "summary.json", "neither a sweep's nor a fuzz run's summary");
}

SweepFolder read_sweep_folder(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  const json s = reports::read_json(file);
  SweepFolder f;
  f.dir = dir;
  f.estimator = get<std::string>(s, "estimator", file);
  f.scenario = get<std::string>(s, "scenario", file);
  f.fingerprint = s.value("fingerprint", std::string());
  f.complete = s.value("complete", true) && !s.value("partial", false);
  for (const char* key : {"scenario", "times", "trigger_level", "noise_sigma_s", "depth_m",
                          "depth_given", "seed", "tolerance", "velocity_mps"})
    if (s.contains(key)) f.experiment[key] = s[key];
  f.provenance = s.value(reports::kProvenanceKey, json());
  f.grid = grid_from_summary(s, file);
  f.cells = read_cells(dir / "cells.csv", f.grid);
  return f;
}

std::string provenance_field(const json& provenance, const char* key) {
  if (!provenance.is_object() || !provenance.contains(key) || !provenance[key].is_string())
    return {};
  return provenance[key].get<std::string>();
}

FuzzFolder read_fuzz_folder(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  const json s = reports::read_json(file);
  FuzzFolder f;
  f.dir = dir;
  f.estimator = get<std::string>(s, "estimator", file);
  f.cases = get<long long>(s, "cases", file);
  f.interrupted = s.value("interrupted", false);
  f.provenance = s.value(reports::kProvenanceKey, json());
  const json& failures = field(s, "failures", file);
  if (!failures.is_array()) throw InputError(file.string(), "failures", "expected a list");
  for (const json& j : failures) {
    FuzzFailure x;
    x.signature = get<std::string>(j, "signature", file);
    x.property = j.value("property", std::string());
    x.finding = j.value("finding", std::string());
    x.detail = j.value("detail", std::string());
    x.reproducer = j.value("reproducer", std::string());
    x.command = j.value("command", std::string());
    f.failures.push_back(std::move(x));
  }
  return f;
}

}  // namespace lblcheck::diff
