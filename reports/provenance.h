// Where a result came from, stated the same way in every summary.json,
// junit.xml and CSV sidecar: the lblcheck build, the command line, the
// date, the scenario and the estimator. Everything else in those files is a
// function of the inputs; these fields are the only ones that differ between
// two runs of the same experiment (date, command line) or two builds
// (version), so comparisons of results skip the "provenance" object.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "reports/junit.h"

namespace lblcheck::reports {

struct Provenance {
  std::string lblcheck_version;      // core/build_version.h
  std::string command_line;          // core/invocation.h; empty outside the CLI
  std::string date_utc;              // ISO 8601 UTC, when the process started
  std::string scenario_fingerprint;  // scenario_fingerprint(); empty: no one scenario
  std::string estimator_name;        // EstimatorIdentity; empty: none, or it does not say
  std::string estimator_version;
};

// The key every writer puts the record under.
inline constexpr const char* kProvenanceKey = "provenance";

// This process's version, command line and start date with the given
// scenario and estimator.
Provenance this_run_provenance(std::string scenario_fingerprint, std::string estimator_name = "",
                               std::string estimator_version = "");

// {"lblcheck_version": ..., "command_line": ..., "date_utc": ...,
//  "scenario_fingerprint": ..., "estimator_name": ..., "estimator_version": ...}
nlohmann::json provenance_json(const Provenance& p);

// The same keys as JUnit <properties>, first in every suite.
void add_provenance_properties(std::vector<JunitSuite>& suites, const Provenance& p);

// The sidecar of a CSV file: PATH.json ("cells.csv" -> "cells.csv.json"),
// so the CSV itself starts with its header row.
std::filesystem::path csv_sidecar_path(const std::filesystem::path& csv_path);

// Writes the sidecar atomically: {"provenance": ..., "file": NAME, ...metadata}.
void write_csv_sidecar(const std::filesystem::path& csv_path, const Provenance& p,
                       const nlohmann::json& metadata = nlohmann::json::object());

}  // namespace lblcheck::reports
