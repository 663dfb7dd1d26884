// Reading back the report folders that `sweep` and `fuzz` (and `merge`)
// write, for comparing two runs: which kind a folder is, the sweep's grid
// and leaves from summary.json and cells.csv, the fuzz run's failure
// signatures from summary.json. Errors name the file, line and column.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/cell_result.h"
#include "sweep/grid.h"

namespace lblcheck::diff {

enum class ReportKind { kSweep, kFuzz };
const char* to_string(ReportKind kind);

// From DIR/summary.json's keys; InputError when the folder holds neither.
ReportKind report_kind(const std::filesystem::path& dir);

struct SweepFolder {
  std::filesystem::path dir;
  std::string estimator, scenario, fingerprint;
  bool complete = true;  // false: an interrupted or --partial run
  // The experiment: what the pings were (times, trigger, noise, depth,
  // seed, scenario) and how they were judged (tolerance), as summary.json
  // gives them. Two sweeps compare only when these agree.
  nlohmann::json experiment;
  // summary.json's provenance (null for a folder written before it): who
  // made the results, never part of the comparison, except its scenario
  // fingerprint, which must agree when both folders state it.
  nlohmann::json provenance;
  sweep::SweepGrid grid;
  std::vector<sweep::CellResult> cells;  // every leaf (cells.csv), key from level,ix,iy
};

// Reads DIR/summary.json and DIR/cells.csv. A cells.csv without the level,
// ix and iy columns (written before they existed) is read when the sweep
// had no refinement (every cell a base cell, placed from its centre), and
// is otherwise refused with what to do.
SweepFolder read_sweep_folder(const std::filesystem::path& dir);

struct FuzzFailure {
  std::string signature;  // property/finding[/shape]: the dedup key
  std::string property, finding, detail, reproducer, command;
};

struct FuzzFolder {
  std::filesystem::path dir;
  std::string estimator;
  long long cases = 0;
  bool interrupted = false;
  nlohmann::json provenance;          // as in SweepFolder
  std::vector<FuzzFailure> failures;  // one per signature, as the run reported them
};

FuzzFolder read_fuzz_folder(const std::filesystem::path& dir);

// A string of a folder's provenance ("" when it has none or lacks the key).
std::string provenance_field(const nlohmann::json& provenance, const char* key);

}  // namespace lblcheck::diff
