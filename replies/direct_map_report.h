// What trigger-study --direct-map and the demo's multipath section write
// and tell: per level, beacon and node, the direct path's fate (direct,
// missed, out-triggered, shadowed) with the range error a bounced reply
// gives, as DIR/direct_map.csv, and the share of each fate per level and beacon.
#pragma once

#include <cstddef>
#include <filesystem>

#include "replies/direct_path_map.h"
#include "replies/trigger_study.h"
#include "scenarios/scenario.h"

namespace lblcheck {

// Fractions of the grid's nodes; they add up to 1.
struct DirectStatusShares {
  double direct = 0.0, missed = 0.0, out_triggered = 0.0, shadowed = 0.0;
};

// For one level and beacon of a study run with options.direct_map.
DirectStatusShares direct_status_shares(const TriggerStudyResult& result,
                                        const TriggerStudyCell& cell);

// csv_path (a row per level, node and beacon: level, x_m, y_m, beacon,
// direct_status, trigger_path, range_error_m) and its provenance sidecar,
// both written atomically. The study must have been run with
// options.direct_map; throws InputError otherwise.
void write_direct_map_csv(const Scenario& scenario, const TriggerStudyOptions& options,
                          const TriggerStudyResult& result, const std::filesystem::path& csv_path);

}  // namespace lblcheck
