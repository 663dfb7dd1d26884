// A reply-time table (the paper's "LBL Simulation Results"): the one-way
// reply time of every beacon at every node of a regular grid over the
// receiver area, pre-computed with an acoustic model so that a simulation can
// interpolate reply times in real time (replies/bilinear.h). Each entry
// keeps which arrival triggered it, so a table built at too high a trigger
// level shows where it went wrong.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "replies/reply_source.h"

namespace lblcheck {

struct ReceiverGrid;

// Nodes of a table: a horizontal slice at depth_m, x0..x1 east by y0..y1
// north (END frame, metres), nx by ny nodes including both edges.
struct TableGrid {
  double x0_m = 0.0, y0_m = 0.0, x1_m = 100.0, y1_m = 100.0;
  double depth_m = 10.0;
  int nx = 2, ny = 2;

  double dx_m() const { return (x1_m - x0_m) / (nx - 1); }
  double dy_m() const { return (y1_m - y0_m) / (ny - 1); }
  // Node coordinates; the last node is exactly the far edge (no accumulated rounding).
  double x_m(int ix) const { return ix == nx - 1 ? x1_m : x0_m + ix * dx_m(); }
  double y_m(int iy) const { return iy == ny - 1 ? y1_m : y0_m + iy * dy_m(); }
  Vec3 node_end_m(int ix, int iy) const { return {x_m(ix), y_m(iy), depth_m}; }
  std::size_t nodes() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
};

// Largest table accepted (nodes x beacons entries), so a typo in the spacing
// is an error, not an exhausted memory.
inline constexpr std::size_t kMaxTableEntries = 50'000'000;

// The grid over `area` (its x/y extent, at its depth) with `spacing_m`
// between nodes. The spacing must divide both extents (to 1e-6 of a cell);
// throws InputError::option("spacing_m", ...) otherwise or for a non-positive,
// non-finite spacing or a grid beyond kMaxTableEntries / 4 nodes.
TableGrid table_grid_over(const ReceiverGrid& area, double spacing_m);

struct ReplyTable {
  // How the table was made (the CSV's leading comment block).
  std::string scenario_name;
  std::string model;  // exact | image | grt | arr:FILE
  double trigger_level = std::numeric_limits<double>::quiet_NaN();  // volts; NaN for exact
  double sound_speed_mps = 1535.0;  // nominal speed (scenarios/lbl_config.h)
  double spacing_m = 1.0;
  std::string lblcheck_version = "unknown";
  std::vector<Beacon> beacons;
  TableGrid grid;
  // entries[(ix * ny + iy) * beacons.size() + b]: node-major, column-wise
  // like the paper's Figure 5, beacons in scenario order.
  std::vector<BeaconReply> entries;

  std::size_t index(int ix, int iy, std::size_t beacon) const {
    return (static_cast<std::size_t>(ix) * static_cast<std::size_t>(grid.ny) +
            static_cast<std::size_t>(iy)) *
               beacons.size() +
           beacon;
  }
  const BeaconReply& at(int ix, int iy, std::size_t beacon) const {
    return entries[index(ix, iy, beacon)];
  }
};

struct TableBuildOptions {
  std::string model = "exact";  // exact | image | grt | arr:FILE (make_reply_source kinds)
  double trigger_level =
      std::numeric_limits<double>::quiet_NaN();  // volts; needed by image, grt, arr
  double spacing_m = 1.0;
  int threads = 1;  // <= 0: one per hardware thread; the table is identical for any count

  // Throws InputError naming the option (--model, --trigger, --spacing-m, --threads).
  void validate() const;
};

// Builds the table over the scenario's receiver area with the chosen model.
// Throws InputError for bad options or a scenario the model cannot handle.
ReplyTable build_reply_table(const Scenario& scenario, const TableBuildOptions& options);

// The same over an explicit grid and source (tests, the trigger study).
// `source` must be safe to call from several threads (ReplySource contract).
ReplyTable build_reply_table(const Scenario& scenario, const ReplySource& source,
                             const TableGrid& grid, const std::string& model, double trigger_level,
                             int threads);

// Refuses (InputError at `where`, naming what differs) a table built for
// other beacons (ids or positions), another receiver area or depth, or
// another sound speed than the scenario's.
void require_table_matches(const ReplyTable& table, const Scenario& scenario,
                           const std::string& where);

}  // namespace lblcheck
