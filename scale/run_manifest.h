// run.json: what every shard of a sharded sweep computes, written by the
// first shard to start and checked by every other (a shard started with other
// options or another shard count is refused), and all that `lblcheck merge`
// needs to write the report without the command line: the scenario, the
// sweep's options and the estimator. Its bytes depend only on those, never
// on which shard wrote it.
#pragma once

#include <filesystem>
#include <string>

#include "scenarios/scenario.h"
#include "sweep/sweep_options.h"

namespace lblcheck::scale {

struct SweepManifest {
  Scenario scenario;
  sweep::SweepOptions options;
  EstimatorSpec estimator;
  std::string estimator_identity;  // spec, options, fix timeout: enters the fingerprint
  std::string fingerprint;         // sweep_fingerprint(): the unsharded sweep's
  int shards = 1;
};

std::string manifest_text(const SweepManifest& m);
// Throws InputError naming the file for a manifest it cannot read.
SweepManifest read_manifest(const std::filesystem::path& file);

// Writes DIR/run.json, or checks the one there describes the same run.
// Throws InputError when DIR holds another sweep or another shard count.
void commit_manifest(const std::filesystem::path& run_dir, const SweepManifest& m);

inline std::filesystem::path manifest_path(const std::filesystem::path& run_dir) {
  return run_dir / "run.json";
}

}  // namespace lblcheck::scale
