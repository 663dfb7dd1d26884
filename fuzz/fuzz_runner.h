// The `lblcheck fuzz` engine: seeded cases, property checks within a time
// budget, greedy shrinking towards the nominal geometry, failure signatures,
// reproducer files and the corpus that the next run replays first.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fuzz/checks.h"
#include "transport/estimator_client.h"
#include "transport/resource_meter.h"

namespace lblcheck::fuzz {

struct FuzzOptions {
  std::string estimator_spec;
  std::map<std::string, std::string> estimator_options;
  std::vector<Property> properties = all_properties();
  double time_budget_s = 10.0;       // wall clock for new cases (corpus replay comes first)
  uint64_t seed = 1;                 // same seed, same cases
  int64_t max_cases = 0;             // 0: until the budget is spent; else exactly this many cases,
                                     // shrunk by steps only: the same cases on any machine
  double shrink_budget_s = 5.0;      // per failure
  int max_shrink_steps = 400;        // per failure: candidate evaluations
  bool in_process = false;           // load shared-library estimators into this process
  double fix_timeout_s = 1.0;        // per fix, out-of-process transports
  bool stop_at_first = false;        // stop after the first new failure signature
  std::filesystem::path corpus_dir;  // empty: no corpus
  std::filesystem::path out_dir;     // reproducers/ and (nightly) the report
  PropertyTolerances tolerances;
  ResourceLimits resources;  // DEADLINE_MISS and LEAK (latency and memory are always measured)
  // Without max_cases, the run goes on past the time budget until this many
  // fixes were metered, or a leak is already evident (the nightly profile: a
  // leak is judged over 1e5 fixes).
  int64_t min_metered_fixes = 0;
  const std::atomic<bool>* stop = nullptr;  // set to interrupt: the report covers the cases run
  // One shard of a campaign: the cases i with i mod shard_count ==
  // shard_index (their seeds are the run's, case_seed(seed, i)), so the
  // shards together run the unsharded campaign's cases.
  int shard_index = 0, shard_count = 1;
  bool write_corpus = true;      // false: new failures only under out_dir (a merge adds them)
  std::string validate() const;  // empty when valid
};

struct FailureRecord {
  Property property = Property::kExact;
  std::string signature;  // property/outcome/coarse location
  PropertyResult result;  // shrunk
  Genome genome;          // shrunk
  Genome original;        // as generated
  uint64_t case_index = 0;
  int shrink_steps = 0;
  double found_after_s = 0.0;  // wall time from the start of the run (timing, not a result)
  bool known = false;          // the corpus already held this signature
  bool from_corpus = false;
  std::filesystem::path reproducer;  // written file
  std::string command;               // exact reproducing command
};

struct PropertyStats {
  int64_t cases = 0, passed = 0, discarded = 0, failed = 0;
};

struct FuzzReport {
  std::string capabilities;  // what the estimator declared (EstimatorCapabilities::describe)
  EstimatorIdentity estimator_identity;  // its name and version, for the provenance
  // Layouts create() refused though the harness holds them valid: capability
  // limits, not failures ("refuses layouts of 5 beacons: <its reason>" -> cases).
  std::map<std::string, int64_t> capability_limits;
  std::map<Property, PropertyStats> stats;
  std::vector<FailureRecord> failures;  // one per signature
  // What the estimator cost (latency, resident memory) over every fix of the
  // run, and the resource verdicts: failures of the run as a whole, with no
  // genome or reproducer.
  ResourceSummary resources;
  std::vector<ResourceFailure> resource_failures;
  int corpus_replayed = 0, corpus_still_failing = 0;
  int64_t cases = 0;
  double elapsed_s = 0.0;
  bool interrupted = false;  // the stop flag ended the run early
  bool failed() const { return !failures.empty() || !resource_failures.empty(); }
};

// The command that re-checks a reproducer file with these options.
std::string reproduce_command(const FuzzOptions& o, const std::filesystem::path& file);

// Signature: property/finding[/shape], e.g. "exact/NO_FIX",
// "exact/WRONG_FIX/mirror", "outlier/SILENT_OUTLIER". What the failure is,
// never where, nor which flags came with it (they vary with the case, not
// the defect): one defect gives one signature per property wherever it
// shows, and shrinking keeps the signature it started from, so two defects
// do not fold. A failure of create() itself is "create/CRASH" (TIMEOUT,
// REFUSED_PAPER_LAYOUT) whatever property met it.
std::string failure_signature(Property p, const PropertyResult& r);

// Runs the fuzzer. `log` receives one line per failure and progress notes.
// Throws SetupError when the estimator cannot be opened, InputError for bad options.
FuzzReport run_fuzz(const FuzzOptions& options, const std::function<void(const std::string&)>& log);

// Re-checks one corpus/reproducer file against `client`; the property and
// genome come from the file's ping note. Throws InputError for a file that is
// not a fuzz reproducer.
struct ReplayOutcome {
  Property property = Property::kExact;
  std::string signature;
  PropertyResult result;
};
ReplayOutcome replay_reproducer(const std::filesystem::path& file, EstimatorClient& client,
                                const PropertyTolerances& tol);

// Writes the report folder (index.html, summary.json, junit.xml).
void write_fuzz_report(const FuzzOptions& options, const FuzzReport& report,
                       const std::filesystem::path& dir);

}  // namespace lblcheck::fuzz
