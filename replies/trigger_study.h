// Trigger levels against the paper's bound (its "Trigger Level" section and
// Figures 8 to 10): for each trigger level of a scenario, a reply-time table
// over the receiver area, summarised per beacon as the fraction of nodes
// where the direct path triggers, where a later arrival does (a reply time,
// hence a range, too long) and where nothing does, with the range error
// (reply time - distance / c) x c it causes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "replies/reply_table.h"

namespace lblcheck {

struct TriggerStudyOptions {
  std::string model = "image";  // image | grt (a model that synthesises the signal)
  double spacing_m = 1.0;       // table spacing over the receiver area
  int threads = 1;              // <= 0: all cores; results identical for any count
  // Also decide, per beacon and node, whether a direct eigen-ray exists
  // (replies/direct_path_map.h): the shadowed / out-triggered map.
  bool direct_map = false;

  // Throws InputError naming --model, --spacing-m or --threads.
  void validate() const;
};

struct TriggerStudyCell {
  double level = 0.0;  // volts
  std::size_t beacon = 0;
  std::string beacon_id;
  std::size_t nodes = 0;
  double direct_fraction = 0.0, later_fraction = 0.0, none_fraction = 0.0;
  // Over the nodes with a reply (direct or later); NaN when none replied.
  double max_range_error_m = 0.0, mean_range_error_m = 0.0;
  // range_error_m[iy * grid.nx + ix]; NaN where nothing triggered.
  std::vector<double> range_error_m;
  // replies[iy * grid.nx + ix]: what triggered there.
  std::vector<BeaconReply> replies;
};

struct TriggerStudyResult {
  TableGrid grid;
  double r_max_m = 0.0;                 // largest beacon-to-area distance
  double level_bound = 0.0;             // R Q / r_max (oracle trigger_level_bound)
  std::vector<TriggerStudyCell> cells;  // level-major, then beacon order
  // With options.direct_map: direct_eigen_ray[beacon][iy * grid.nx + ix].
  std::vector<std::vector<bool>> direct_eigen_ray;
};

// Largest distance from any beacon to the receiver area (a corner of it, at its depth).
double largest_beacon_to_area_m(const std::vector<Beacon>& beacons, const TableGrid& grid);

// Summarises one table (built at some trigger level) per beacon.
std::vector<TriggerStudyCell> summarise_trigger_table(const ReplyTable& table);

// Builds a table per trigger level of the scenario and summarises them.
// Throws InputError for bad options or a scenario without trigger levels.
TriggerStudyResult run_trigger_study(const Scenario& scenario, const TriggerStudyOptions& options);

}  // namespace lblcheck
