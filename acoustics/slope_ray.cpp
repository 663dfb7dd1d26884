#include "acoustics/slope_ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acoustics/ray_segment.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

// A flat waveguide as deep as the tilted bottom gets within the legs'
// reach, its profile held at the last sample's speed below it (as
// SoundSpeedProfile::at does): the tracer's own bottom is never met first.
Waveguide deep_copy(const Waveguide& water, const Vec3& source, double max_range_m) {
  if (!water.bathymetry) throw InputError("waveguide", "bathymetry", "needs a bathymetry");
  const BottomPlane& plane = water.bathymetry->plane;
  Waveguide deep = water;
  deep.bathymetry.reset();
  deep.depth_m =
      std::max(water.depth_m, plane.depth_at(source.x(), source.y()) +
                                  std::hypot(plane.slope_x, plane.slope_y) * max_range_m) +
      1.0;
  SoundSpeedProfile& p = deep.sound_speed;
  if (!p.is_constant() && !p.depth_m.empty() && p.depth_m.back() < deep.depth_m) {
    p.depth_m.push_back(deep.depth_m);
    p.speed_mps.push_back(p.speed_mps.back());
  }
  return deep;
}

struct Crossing {
  bool found = false;
  double t_s = 0.0, s_m = 0.0, rho_m = 0.0, z_m = 0.0, theta_rad = 0.0;
  int surface_bounces = 0, bottom_bounces = 0;
};

// The first point where the leg meets the bottom line z = zb0 + s_a rho of
// its vertical plane (at range <= rho_limit). On one arc the height above
// the line, f = z - zb0 - s_a rho, changes monotonically except where the
// ray runs parallel to the line (theta = atan(s_a)), so each arc is split
// there and searched for a sign change by bisection on the arc length.
Crossing first_crossing(const RayPath& ray, double zb0_m, double s_a, double rho_limit_m,
                        bool starts_on_bottom) {
  Crossing out;
  const double theta_parallel = std::atan(s_a);
  for (size_t i = 0; i + 1 < ray.nodes.size(); ++i) {
    const RayNode& a = ray.nodes[i];
    if (a.rho_m > rho_limit_m) break;
    const double length_m = ray.nodes[i + 1].s_m - a.s_m;
    if (!(length_m > 0.0)) continue;
    const auto f = [&](double sigma) {
      const SegmentDisplacement p = displacement_at_arclength(a.seg, sigma);
      return a.z_m + p.d_z_m - zb0_m - s_a * (a.rho_m + p.d_rho_m);
    };
    double cuts[3] = {0.0, length_m, length_m};
    int pieces = 1;
    if (a.seg.kappa_per_m != 0.0) {
      const double split = (theta_parallel - a.seg.theta_rad) / a.seg.kappa_per_m;
      if (split > 0.0 && split < length_m) cuts[1] = split, pieces = 2;
    }
    for (int k = 0; k < pieces; ++k) {
      double lo = cuts[k], hi = cuts[k + 1];
      double f_lo = f(lo);
      const double f_hi = f(hi);
      // Leaving the bottom: the start is on the line, heading into the water.
      if (starts_on_bottom && i == 0 && k == 0) f_lo = std::min(f_lo, -0.0);
      if (!(f_lo < 0.0 && f_hi >= 0.0)) continue;
      for (int it = 0; it < 60 && hi - lo > 1e-13 * length_m; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < 0.0 ? lo : hi) = mid;
      }
      if (starts_on_bottom && i == 0 && hi < 1e-9) continue;  // the start itself
      const SegmentPoint p = point_at_arclength(a.seg, hi);
      if (a.rho_m + p.d_rho_m > rho_limit_m) return out;
      out.found = true;
      out.t_s = a.t_s + p.dt_s;
      out.s_m = a.s_m + hi;
      out.rho_m = a.rho_m + p.d_rho_m;
      out.z_m = a.z_m + p.d_z_m;
      out.theta_rad = p.theta_rad;
      out.surface_bounces = a.surface_bounces;
      out.bottom_bounces = a.bottom_bounces;
      return out;
    }
  }
  return out;
}

}  // namespace

SlopeRayTracer::SlopeRayTracer(const Waveguide& water, const Vec3& source_end_m, double max_range_m)
    : deep_(make_layered_water(deep_copy(water, source_end_m, max_range_m))),
      plane_(water.bathymetry->plane),
      source_(source_end_m) {
  limits_.max_range_m = max_range_m;
}

double SlopeRayTracer::max_speed_mps() const {
  double c = 0.0;
  for (const SoundSpeedLayer& l : deep_.layers)
    c = std::max({c, l.c_top_mps, l.c_at(l.z_bottom_m)});
  return c;
}

SlopeShot SlopeRayTracer::shoot(double declination_rad, double azimuth_rad,
                                const std::vector<int>& surface_per_leg,
                                const Vec3& receiver_end_m) const {
  SlopeShot shot;
  Vec3 q = source_;
  double theta = declination_rad;
  Eigen::Vector2d u(std::cos(azimuth_rad), std::sin(azimuth_rad));
  const Vec3 normal = plane_.outward_normal();
  for (size_t leg = 0; leg < surface_per_leg.size(); ++leg) {
    if (!(q.z() >= 0.0 && q.z() <= deep_.depth_m)) return shot;
    const bool last = leg + 1 == surface_per_leg.size();
    const Eigen::Vector2d w(receiver_end_m.x() - q.x(), receiver_end_m.y() - q.y());
    const double along_m = w.dot(u);
    if (last && !(along_m > 0.0)) return shot;
    // The leg follows the plan only if it meets the tilted bottom (or, the
    // last one, reaches the receiver's range) before its next boundary after
    // the planned surface reflections: the tracer may stop there. The last
    // leg is needed only up to the receiver's range.
    RayLimits limits = limits_;
    limits.max_reflections = surface_per_leg[leg];
    if (last) limits.max_range_m = std::min(limits.max_range_m, along_m * (1.0 + 1e-9) + 1e-6);
    // One node buffer per thread, reused by every leg of every shot.
    thread_local RayPath ray;
    trace_ray_into(deep_, q.z(), theta, limits, ray);
    const double s_a = plane_.slope_x * u.x() + plane_.slope_y * u.y();
    const double zb0 = plane_.depth_at(q.x(), q.y());
    const double limit_m = last ? along_m : std::numeric_limits<double>::infinity();
    const Crossing c = first_crossing(ray, zb0, s_a, limit_m, leg > 0);
    if (last) {
      if (c.found) return shot;
      const RayAtRange at = ray_at_range(ray, along_m);
      if (!at.reached || at.extrapolated) return shot;
      const RayNode& node = ray.nodes[segment_at_range(ray, along_m)];
      if (node.bottom_bounces != 0 || node.surface_bounces != surface_per_leg[leg]) return shot;
      const SegmentPoint p = point_at_range(node.seg, along_m - node.rho_m);
      shot.lateral_m = Eigen::Vector2d(-u.y(), u.x()).dot(w);
      shot.depth_miss_m =
          at.z_unf_m - (surface_per_leg[leg] == 0 ? receiver_end_m.z() : -receiver_end_m.z());
      shot.time_s += at.t_s;
      shot.path_m += at.s_m;
      shot.cos_at_receiver = p.cos_t;
      shot.c_at_receiver_mps = p.c_mps;
      shot.valid = true;
      return shot;
    }
    if (!c.found || c.bottom_bounces != 0 || c.surface_bounces != surface_per_leg[leg]) return shot;
    shot.time_s += c.t_s;
    shot.path_m += c.s_m;
    const Vec3 d(std::cos(c.theta_rad) * u.x(), std::cos(c.theta_rad) * u.y(),
                 std::sin(c.theta_rad));
    const Vec3 reflected = d - 2.0 * d.dot(normal) * normal;
    const double horizontal = std::hypot(reflected.x(), reflected.y());
    if (!(horizontal > 1e-12)) return shot;
    q = Vec3(q.x() + c.rho_m * u.x(), q.y() + c.rho_m * u.y(), c.z_m);
    u = Eigen::Vector2d(reflected.x(), reflected.y()) / horizontal;
    theta = std::atan2(reflected.z(), horizontal);
  }
  return shot;
}

}  // namespace lblcheck
