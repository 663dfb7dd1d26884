// The whole conformance run of `lblcheck conform`: every check of the fixed
// battery (battery.h, hand-picked cases) and a bounded, deterministic run of
// every property (properties.h) on generated genomes, one verdict per check,
// and the certificate written from it (index.html and junit.xml).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "lblcheck/conformance/properties.h"
#include "lblcheck/conformance/verdict.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance {

// Options struct: validate() first; its messages name the field.
struct ConformOptions {
  // Generated cases per property; case i of property p is the genome of
  // case_seed(seed, i * kPropertyCount + p - 1), the case `lblcheck fuzz`
  // draws for p at that index, so a failure here is one the fuzzer finds.
  int property_cases = 25;
  uint64_t seed = 1;
  PropertyTolerances tolerances;
  std::string validate() const;  // empty when valid
};

enum class CheckFamily { kBattery, kProperty };
const char* to_string(CheckFamily family);  // "battery", "property"

struct CheckVerdict {
  CheckFamily family = CheckFamily::kBattery;
  std::string name;  // the battery check's name, or the property's name
  bool passed = false;
  std::string detail;  // what failed and where, or a summary when passed
  double time_s = 0.0;
  // Properties: the generated cases and how they came out.
  int cases = 0, case_passes = 0, discards = 0, failures = 0;
  std::string genome;  // the first failing genome (genome_to_text), replayable
};

// The version of lblcheck this library is part of: git describe of its
// source at build time ("0.1.0+g2598ede"), or the project version ("0.1.0").
const char* lblcheck_version();

struct ConformReport {
  std::string lblcheck_version;  // of the harness that judged
  std::string estimator_spec;
  std::string estimator;  // what the estimator says it is (EstimatorClient::describe)
  EstimatorIdentity estimator_identity;  // its name and version (EstimatorClient::identity)
  uint64_t seed = 1;
  int property_cases = 0;
  std::vector<CheckVerdict> checks;  // the battery's checks in order, then the properties
  bool passed() const;
  int failed_count() const;
};

// Runs everything against `spec`. Throws SetupError when the estimator cannot
// be opened or configured for the paper's square at all (bad spec, missing
// file, unknown option): that is input to correct, not a verdict. `progress`
// receives one line per check.
ConformReport run_conformance(const std::string& spec, const EstimatorOptions& options,
                              const ConformOptions& conform,
                              const std::function<void(const std::string&)>& progress = {});

// The certificate: DIR/index.html (one row per check, its verdict and
// detail), DIR/junit.xml (one suite per family, one case per check, the
// check's name as the case name, the provenance as properties) and
// DIR/summary.json (provenance, verdict, one object per check). Written
// atomically; DIR is created.
void write_certificate(const ConformReport& report, const std::filesystem::path& dir);

}  // namespace lblcheck::conformance
