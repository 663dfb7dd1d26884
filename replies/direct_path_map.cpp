#include "replies/direct_path_map.h"

#include <algorithm>

#include "acoustics/grt_model.h"
#include "acoustics/slope_grt.h"
#include "core/errors.h"
#include "replies/grt_scenario_options.h"
#include "replies/internal/grt_reply_source.h"
#include "replies/internal/trigger_reply.h"
#include "scenarios/scenario.h"

namespace lblcheck {

const char* direct_status_name(DirectStatus status) {
  switch (status) {
    case DirectStatus::kDirect:
      return "direct";
    case DirectStatus::kMissed:
      return "missed";
    case DirectStatus::kOutTriggered:
      return "out_triggered";
    case DirectStatus::kShadowed:
      return "shadowed";
  }
  return "?";
}

DirectStatus direct_status(bool direct_eigen_ray, const BeaconReply& reply) {
  if (!direct_eigen_ray) return DirectStatus::kShadowed;
  if (!reply.replied) return DirectStatus::kMissed;
  return reply.bounces == 0 ? DirectStatus::kDirect : DirectStatus::kOutTriggered;
}

namespace {

// exists[iy * nx + ix] = has_direct(node) over the grid, the beacon's own
// node left true (its reply is immediate).
template <class HasDirect>
void fill_grid(const TableGrid& grid, const Vec3& beacon_end_m, std::vector<bool>& exists,
               const HasDirect& has_direct) {
  for (int iy = 0; iy < grid.ny; ++iy)
    for (int ix = 0; ix < grid.nx; ++ix) {
      const Vec3 node = grid.node_end_m(ix, iy);
      if (touches_beacon(node, beacon_end_m)) continue;
      exists[static_cast<std::size_t>(iy) * grid.nx + ix] = has_direct(node);
    }
}

}  // namespace

std::vector<std::vector<bool>> direct_eigen_rays(const Scenario& scenario, const std::string& model,
                                                 const TableGrid& grid) {
  std::vector<std::vector<bool>> exists(scenario.beacons.size(),
                                        std::vector<bool>(grid.nodes(), true));
  if (model == "image") return exists;
  if (model != "grt")
    throw InputError::option("model",
                             "the direct-path map needs model image or grt, got '" + model + "'");
  // Direct rays only (no reflection): nothing else is needed to decide.
  GrtOptions direct_only =
      grt_options_from(scenario.grt, scenario.max_bounces, scenario.source + ": grt");
  direct_only.max_bounces = 0;
  for (std::size_t b = 0; b < scenario.beacons.size(); ++b) {
    const Beacon& beacon = scenario.beacons[b];
    if (scenario.water.has_sloping_bottom()) {
      const SlopeGrtModel sloping(scenario.water, beacon.pos_end_m,
                                  sloping_reach_m(scenario, beacon), 0);
      fill_grid(grid, beacon.pos_end_m, exists[b],
                [&](const Vec3& node) { return !sloping.eigen_rays(node).empty(); });
      continue;
    }
    double reach_m = 1.0;
    for (double x : {grid.x0_m, grid.x1_m})
      for (double y : {grid.y0_m, grid.y1_m})
        reach_m =
            std::max(reach_m, std::hypot(x - beacon.pos_end_m.x(), y - beacon.pos_end_m.y()) + 1.0);
    const GrtModel flat(scenario.water, beacon.pos_end_m, reach_m, direct_only);
    fill_grid(grid, beacon.pos_end_m, exists[b], [&](const Vec3& node) {
      const auto rays = flat.eigen_rays(node);
      return std::any_of(rays.begin(), rays.end(), [](const EigenRay& e) {
        return e.surface_bounces + e.bottom_bounces == 0;
      });
    });
  }
  return exists;
}

}  // namespace lblcheck
