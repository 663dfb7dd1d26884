#include "replies/trigger_study.h"

#include <algorithm>
#include <cmath>

#include "acoustics/signal.h"
#include "core/errors.h"
#include "replies/direct_path_map.h"
#include "scenarios/scenario.h"

namespace lblcheck {

void TriggerStudyOptions::validate() const {
  if (model != "image" && model != "grt")
    throw InputError::option("model",
                             "trigger study model must be image or grt, got '" + model + "'");
  TableBuildOptions table{model, 1.0, spacing_m, threads};
  table.validate();
}

double largest_beacon_to_area_m(const std::vector<Beacon>& beacons, const TableGrid& grid) {
  double r_max = 0.0;
  for (const Beacon& b : beacons)
    for (double x : {grid.x0_m, grid.x1_m})
      for (double y : {grid.y0_m, grid.y1_m})
        r_max = std::max(r_max, (Vec3(x, y, grid.depth_m) - b.pos_end_m).norm());
  return r_max;
}

std::vector<TriggerStudyCell> summarise_trigger_table(const ReplyTable& table) {
  std::vector<TriggerStudyCell> cells(table.beacons.size());
  const TableGrid& g = table.grid;
  for (std::size_t b = 0; b < cells.size(); ++b) {
    TriggerStudyCell& cell = cells[b];
    cell.level = table.trigger_level;
    cell.beacon = b;
    cell.beacon_id = table.beacons[b].id;
    cell.nodes = g.nodes();
    cell.range_error_m.assign(g.nodes(), std::nan(""));
    cell.replies.assign(g.nodes(), BeaconReply{});
    std::size_t direct = 0, later = 0;
    double sum = 0.0, worst = 0.0;
    for (int ix = 0; ix < g.nx; ++ix) {
      for (int iy = 0; iy < g.ny; ++iy) {
        const BeaconReply& e = table.at(ix, iy, b);
        cell.replies[static_cast<std::size_t>(iy) * g.nx + ix] = e;
        if (!e.replied) continue;
        (e.bounces == 0 ? direct : later) += 1;
        const double range_m = (g.node_end_m(ix, iy) - table.beacons[b].pos_end_m).norm();
        const double error_m = e.one_way_s * table.sound_speed_mps - range_m;
        cell.range_error_m[static_cast<std::size_t>(iy) * g.nx + ix] = error_m;
        sum += error_m;
        worst = (direct + later == 1) ? error_m : std::max(worst, error_m);
      }
    }
    const double n = static_cast<double>(cell.nodes);
    cell.direct_fraction = direct / n;
    cell.later_fraction = later / n;
    cell.none_fraction = (cell.nodes - direct - later) / n;
    const std::size_t replied = direct + later;
    cell.max_range_error_m = replied ? worst : std::nan("");
    cell.mean_range_error_m = replied ? sum / static_cast<double>(replied) : std::nan("");
  }
  return cells;
}

TriggerStudyResult run_trigger_study(const Scenario& scenario, const TriggerStudyOptions& options) {
  options.validate();
  if (scenario.trigger_levels.empty())
    throw InputError(scenario.source, "trigger_levels", "the scenario lists no trigger levels");
  TriggerStudyResult result;
  result.grid = table_grid_over(scenario.grid, options.spacing_m);
  result.r_max_m = largest_beacon_to_area_m(scenario.beacons, result.grid);
  result.level_bound = trigger_level_bound(scenario.signal, result.r_max_m);
  for (double level : scenario.trigger_levels) {
    const ReplyTable table =
        build_reply_table(scenario, {options.model, level, options.spacing_m, options.threads});
    for (TriggerStudyCell& cell : summarise_trigger_table(table))
      result.cells.push_back(std::move(cell));
  }
  if (options.direct_map)
    result.direct_eigen_ray = direct_eigen_rays(scenario, options.model, result.grid);
  return result;
}

}  // namespace lblcheck
