#include "scenarios/internal/bellhop3d_env.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/number_text.h"
#include "scenarios/internal/bellhop_env_text.h"

namespace lblcheck {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The grid's finest node spacing: the polar receivers are laid out at least
// this fine, so that each grid receiver has one within it.
double grid_spacing_m(const ReceiverGrid& g) {
  const auto step = [&](double lo, double hi, int n) {
    const int cells = g.cell_centred ? n : n - 1;
    return cells > 0 ? std::abs(hi - lo) / cells : 0.0;
  };
  const double dx = step(g.x0_m, g.x1_m, g.nx), dy = step(g.y0_m, g.y1_m, g.ny);
  const double spacing = dx > 0.0 && dy > 0.0 ? std::min(dx, dy) : std::max(dx, dy);
  return spacing > 0.0 ? spacing : 1.0;  // one receiver: any spacing serves
}

double wrap_deg(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

// The shortest arc of bearings holding every bearing given (degrees from
// +x): it starts after the widest gap between neighbours, so its end may
// pass 360 (Bellhop needs increasing bearings, not ones below 360).
struct BearingArc {
  double start_deg = 0.0, span_deg = 0.0;
};
BearingArc covering_arc(std::vector<double> bearings_deg) {
  if (bearings_deg.empty()) return {};
  std::sort(bearings_deg.begin(), bearings_deg.end());
  double widest_gap = 360.0 - bearings_deg.back() + bearings_deg.front();
  double start = bearings_deg.front();
  for (std::size_t i = 1; i < bearings_deg.size(); ++i) {
    const double gap = bearings_deg[i] - bearings_deg[i - 1];
    if (gap > widest_gap) widest_gap = gap, start = bearings_deg[i];
  }
  return {start, 360.0 - widest_gap};
}

// n values from lo to hi, both included (one value when they are equal).
std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  return v;
}

}  // namespace

BellhopEnvironment bellhop3d_environment(const Scenario& s, const Beacon& beacon) {
  const double sx_m = beacon.pos_end_m.x(), sy_m = beacon.pos_end_m.y();
  const double spacing_m = grid_spacing_m(s.grid);

  BellhopEnvironment env;
  env.three_d = true;
  env.receivers = bellhop_text::grid_receivers(s, beacon);
  double r_min_m = INFINITY, r_max_m = 0.0, reach_x_m = 0.0, reach_y_m = 0.0;
  std::vector<double> bearings;
  for (const BellhopReceiver& r : env.receivers) {
    const double r_m = r.range_km * 1000.0;
    if (r_m > 0.0) bearings.push_back(r.bearing_deg);
    r_min_m = std::min(r_min_m, r_m);
    r_max_m = std::max(r_max_m, r_m);
    reach_x_m = std::max(reach_x_m, std::abs(r.x_m - sx_m));
    reach_y_m = std::max(reach_y_m, std::abs(r.y_m - sy_m));
  }

  // Ranges every `spacing_m` or finer, bearings whose arc at the farthest
  // range is as fine: a grid receiver is then within about half a spacing
  // of its nearest polar receiver in range and in arc.
  const int n_r = 1 + static_cast<int>(std::ceil((r_max_m - r_min_m) / spacing_m - 1e-9));
  for (const double r_m : linspace(r_min_m, r_max_m, n_r)) env.ranges_km.push_back(r_m / 1000.0);
  const double step_deg = r_max_m > 0.0 ? spacing_m / r_max_m * kDegPerRad : 360.0;
  const BearingArc arc = covering_arc(bearings);
  const int n_theta = 1 + static_cast<int>(std::ceil(arc.span_deg / step_deg - 1e-9));
  env.bearings_deg = linspace(arc.start_deg, arc.start_deg + arc.span_deg, n_theta);
  const double bearing_step_deg = n_theta > 1 ? arc.span_deg / (n_theta - 1) : 0.0;

  for (BellhopReceiver& receiver : env.receivers) {
    const double r_m = receiver.range_km * 1000.0;
    receiver.polar_range_index =
        n_r == 1 ? 0
                 : static_cast<int>(std::lround((r_m - r_min_m) / (r_max_m - r_min_m) * (n_r - 1)));
    // Bearings just short of the arc's start (rounding) wrap to near 360.
    double from_start = wrap_deg(receiver.bearing_deg - arc.start_deg);
    if (from_start > 0.5 * (360.0 + arc.span_deg)) from_start -= 360.0;
    const long j = bearing_step_deg > 0.0 ? std::lround(from_start / bearing_step_deg) : 0;
    receiver.polar_bearing_index = static_cast<int>(std::clamp(j, 0L, n_theta - 1L));
    const double rp_m = env.ranges_km[receiver.polar_range_index] * 1000.0;
    const double tp = env.bearings_deg[receiver.polar_bearing_index] / kDegPerRad;
    receiver.offset_m = std::hypot(sx_m + rp_m * std::cos(tp) - receiver.x_m,
                                   sy_m + rp_m * std::sin(tp) - receiver.y_m);
  }

  // The beam box reaches 10 % beyond the farthest receiver on each axis, and
  // the bathymetry covers the box (rays leave the grid of a .bty otherwise).
  const double box_x_m = 1.1 * reach_x_m + 1.0, box_y_m = 1.1 * reach_y_m + 1.0;
  const std::array<double, 2> xs_m{sx_m - 1.01 * box_x_m, sx_m + 1.01 * box_x_m};
  const std::array<double, 2> ys_m{sy_m - 1.01 * box_y_m, sy_m + 1.01 * box_y_m};
  const BottomPlane& plane = s.water.bathymetry->plane;
  double deepest_m = 0.0, shallowest_m = INFINITY;
  for (const double x : xs_m) {
    for (const double y : ys_m) {
      deepest_m = std::max(deepest_m, plane.depth_at(x, y));
      shallowest_m = std::min(shallowest_m, plane.depth_at(x, y));
    }
  }
  if (!(shallowest_m > 0.0)) {
    throw InputError(s.source, "water.bathymetry",
                     "the sloping bottom reaches the surface inside BELLHOP3D's beam box around "
                     "beacon " +
                         beacon.id + " (x " + format_g9(xs_m[0]) + ".." + format_g9(xs_m[1]) +
                         " m, y " + format_g9(ys_m[0]) + ".." + format_g9(ys_m[1]) + " m: depth " +
                         format_g9(shallowest_m) +
                         " m at a corner); a smaller receiver_grid keeps the box in the water");
  }

  // A plane is exactly the two triangles BELLHOP3D makes of one rectangle.
  std::string bty = "'R' ! rectilinear grid\n2 ! Nx\n";
  bty += format_g9(xs_m[0] / 1000.0) + " " + format_g9(xs_m[1] / 1000.0) + " / ! x (km)\n";
  bty += "2 ! Ny\n";
  bty += format_g9(ys_m[0] / 1000.0) + " " + format_g9(ys_m[1] / 1000.0) + " / ! y (km)\n";
  for (const double y : ys_m) {
    bty += format_g9(plane.depth_at(xs_m[0], y)) + " " + format_g9(plane.depth_at(xs_m[1], y)) +
           " ! depth (m) at y = " + format_g9(y / 1000.0) + " km\n";
  }
  env.bty_text = std::move(bty);

  std::string t = bellhop_text::header(s, beacon, " (BELLHOP3D)");
  // The profile reaches the deepest point of the bathymetry.
  t += bellhop_text::sound_speed(s.water.sound_speed, deepest_m);
  t += std::string("'") + bellhop_text::bottom_option(s) +
       "~' 0.0 ! Bottom option (~: the .bty bathymetry), sigma\n";
  t += "1 ! NSx\n  " + format_g9(sx_m / 1000.0) + " / ! Sx (km)\n";
  t += "1 ! NSy\n  " + format_g9(sy_m / 1000.0) + " / ! Sy (km)\n";
  t += "1 ! NSz\n  " + format_g9(beacon.pos_end_m.z()) + " / ! Sz (m)\n";
  t += "1 ! NRz\n  " + format_g9(s.grid.depth_m) + " / ! Rz (m)\n";
  t += bellhop_text::counted_list(env.ranges_km, "Rr", "km");
  t += bellhop_text::counted_list(env.bearings_deg, "theta", "degrees counter-clockwise from +x");
  // A: arrivals (ASCII); G: geometric beams; R: point source; R:
  // rectilinear receivers; 3: full 3-D, rays leave their vertical plane.
  t += "'AG RR3' ! Run type: arrivals, ASCII; point source; 3-D\n";
  t += bellhop_text::elevation_fan();
  t += "0 ! Nbeta (0: Bellhop chooses)\n0 360 / ! beam bearings (degrees)\n";
  t += "0.0 " + format_g9(box_x_m / 1000.0) + " " + format_g9(box_y_m / 1000.0) + " " +
       format_g9(deepest_m + 1.0) +
       " ! step (m, 0: automatic), box x (km), box y (km), box depth (m)\n";
  env.env_text = std::move(t);
  return env;
}

}  // namespace lblcheck
