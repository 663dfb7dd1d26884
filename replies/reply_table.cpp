#include "replies/reply_table.h"

#include <cmath>
#include <string>

#include "acoustics/grt_parallel.h"
#include "core/errors.h"
#include "core/run_control.h"
#include "replies/reply_source_factory.h"
#include "reports/number_format.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

std::string num(double v) {
  return reports::format_round_trip(v);
}

// Node count along one axis: the spacing must divide the extent, since the
// paper's table has nodes on both edges of the area.
int nodes_along(double from_m, double to_m, double spacing_m, const char* axis) {
  const double cells = (to_m - from_m) / spacing_m;
  const double whole = std::round(cells);
  if (!(whole >= 1.0) || std::abs(cells - whole) > 1e-6 || whole > 1e7) {
    throw InputError::option("spacing_m", std::string("spacing ") + num(spacing_m) +
                                              " m does not divide the receiver area's " + axis +
                                              " extent " + num(from_m) + ".." + num(to_m) +
                                              " m into a whole number of cells");
  }
  return static_cast<int>(whole) + 1;
}

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

TableGrid table_grid_over(const ReceiverGrid& area, double spacing_m) {
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0)
    throw InputError::option(
        "spacing_m", "spacing must be a finite number of metres > 0, got " + num(spacing_m));
  TableGrid grid;
  grid.x0_m = area.x0_m;
  grid.y0_m = area.y0_m;
  grid.x1_m = area.x1_m;
  grid.y1_m = area.y1_m;
  grid.depth_m = area.depth_m;
  grid.nx = nodes_along(area.x0_m, area.x1_m, spacing_m, "x");
  grid.ny = nodes_along(area.y0_m, area.y1_m, spacing_m, "y");
  if (grid.nodes() > kMaxTableEntries / 4)
    throw InputError::option("spacing_m", "spacing " + num(spacing_m) + " m gives " +
                                              std::to_string(grid.nodes()) +
                                              " nodes, too many for a table");
  return grid;
}

void TableBuildOptions::validate() const {
  if (model != "exact" && model != "image" && model != "grt" && !model.starts_with("arr:"))
    throw InputError::option(
        "model", "unknown model '" + model + "' (expected exact, image, grt or arr:FILE)");
  if (model != "exact" && (!std::isfinite(trigger_level) || trigger_level <= 0.0))
    throw InputError::option(
        "trigger", "model " + model + " needs a trigger level, a finite number of volts > 0");
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0)
    throw InputError::option("spacing_m", "spacing must be a finite number of metres > 0");
  if (threads < 0 || threads > kMaxThreads)
    throw InputError::option("threads",
                             "threads must be 0 (all cores) .. " + std::to_string(kMaxThreads));
}

ReplyTable build_reply_table(const Scenario& scenario, const TableBuildOptions& options) {
  options.validate();
  const TableGrid grid = table_grid_over(scenario.grid, options.spacing_m);
  const auto source = make_reply_source(options.model, scenario, options.trigger_level);
  ReplyTable table = build_reply_table(
      scenario, *source, grid, options.model,
      options.model == "exact" ? std::nan("") : options.trigger_level, options.threads);
  table.spacing_m = options.spacing_m;
  return table;
}

ReplyTable build_reply_table(const Scenario& scenario, const ReplySource& source,
                             const TableGrid& grid, const std::string& model, double trigger_level,
                             int threads) {
  ReplyTable table;
  table.scenario_name = scenario.name;
  table.model = model;
  table.trigger_level = trigger_level;
  table.sound_speed_mps = nominal_sound_speed_mps(scenario.water);
  table.spacing_m = grid.dx_m();
  table.beacons = scenario.beacons;
  table.grid = grid;
  const std::size_t n_beacons = table.beacons.size();
  table.entries.resize(grid.nodes() * n_beacons);
  // Each node writes only its own slots: identical tables for any thread count.
  parallel_for(grid.nodes(), threads, [&](std::size_t node) {
    const int ix = static_cast<int>(node / static_cast<std::size_t>(grid.ny));
    const int iy = static_cast<int>(node % static_cast<std::size_t>(grid.ny));
    const std::vector<BeaconReply> replies = source.replies(grid.node_end_m(ix, iy));
    for (std::size_t b = 0; b < n_beacons && b < replies.size(); ++b)
      table.entries[node * n_beacons + b] = replies[b];
  });
  return table;
}

void require_table_matches(const ReplyTable& table, const Scenario& scenario,
                           const std::string& where) {
  const std::string intro = "table built for another scenario: ";
  if (table.beacons.size() != scenario.beacons.size())
    throw InputError(where, "beacons",
                     intro + "it has " + std::to_string(table.beacons.size()) +
                         " beacons, the scenario " + std::to_string(scenario.beacons.size()));
  for (std::size_t b = 0; b < table.beacons.size(); ++b) {
    const Beacon& t = table.beacons[b];
    const Beacon& s = scenario.beacons[b];
    if (t.id != s.id)
      throw InputError(where, "beacons",
                       intro + "beacon " + std::to_string(b + 1) + " is '" + t.id +
                           "' in the table, '" + s.id + "' in the scenario");
    for (int k = 0; k < 3; ++k) {
      if (!same(t.pos_end_m[k], s.pos_end_m[k]))
        throw InputError(where, "beacons",
                         intro + "beacon " + t.id + " " + "xyz"[k] + "_m is " +
                             num(t.pos_end_m[k]) + " in the table, " + num(s.pos_end_m[k]) +
                             " in the scenario");
    }
  }
  const ReceiverGrid& a = scenario.grid;
  const std::pair<const char*, std::pair<double, double>> extents[] = {
      {"grid_x0_m", {table.grid.x0_m, a.x0_m}},
      {"grid_y0_m", {table.grid.y0_m, a.y0_m}},
      {"grid_x1_m", {table.grid.x1_m, a.x1_m}},
      {"grid_y1_m", {table.grid.y1_m, a.y1_m}},
      {"depth_m", {table.grid.depth_m, a.depth_m}}};
  for (const auto& [name, values] : extents) {
    if (!same(values.first, values.second))
      throw InputError(where, name,
                       intro + "the table's " + name + " is " + num(values.first) +
                           ", the scenario's receiver area has " + num(values.second));
  }
  const double c = nominal_sound_speed_mps(scenario.water);
  if (!same(table.sound_speed_mps, c))
    throw InputError(where, "sound_speed_mps",
                     intro + "the table was built for " + num(table.sound_speed_mps) +
                         " m/s, the scenario's nominal sound speed is " + num(c) + " m/s");
}

}  // namespace lblcheck
