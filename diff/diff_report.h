// `lblcheck diff`'s report folder: diff.json (for CI dashboards and
// scripts), junit.xml (a new or grown region, a new signature: a failure)
// and index.html (both verdict maps side by side, the changes in a table).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "diff/region_diff.h"
#include "diff/signature_diff.h"

namespace lblcheck::diff {

nlohmann::json sweep_diff_json(const SweepFolder& before, const SweepFolder& after,
                               const SweepDiff& d);
nlohmann::json fuzz_diff_json(const FuzzFolder& before, const FuzzFolder& after, const FuzzDiff& d);

void write_sweep_diff(const std::filesystem::path& out_dir, const SweepFolder& before,
                      const SweepFolder& after, const SweepDiff& d);
void write_fuzz_diff(const std::filesystem::path& out_dir, const FuzzFolder& before,
                     const FuzzFolder& after, const FuzzDiff& d);

}  // namespace lblcheck::diff
