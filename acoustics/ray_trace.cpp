#include "acoustics/ray_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace lblcheck {
namespace {

// Whether the direction (sin) is opposite to the start's: a turning point lies between.
bool turned(const SegmentStart& a, double sin_t) {
  return (a.sin_t > 0.0 && sin_t < 0.0) || (a.sin_t < 0.0 && sin_t > 0.0);
}

// A ray that keeps turning inside a duct ends at max_range; this only guards
// against a logic error looping forever.
constexpr size_t kMaxNodes = 1000000;

struct Exit {
  SegmentPoint point;
  bool at_boundary = false;  // false: the segment was cut at max_range
};

// 1 - cos(theta1) after Snell's law takes the ray from speed c0 to c1,
// written without cancellation: 2 sin^2(theta0/2) - cos(theta0) (c1 - c0) / c0.
double one_minus_cos_after(const SegmentStart& a, double theta0, double c1) {
  const double h = std::sin(0.5 * theta0);
  return 2.0 * h * h - a.cos_t * (c1 - a.c_mps) / a.c_mps;
}

// Direction on meeting depth z1 (c1 there), or nothing if the ray turns first.
std::optional<SegmentPoint> meet_depth(const SegmentStart& a, double z0, double z1, double c1,
                                       bool down) {
  const double omc = one_minus_cos_after(a, a.theta_rad, c1);
  if (!(omc > 0.0) && a.kappa_per_m != 0.0) return std::nullopt;
  double sin1 = a.sin_t, cos1 = a.cos_t;
  if (a.kappa_per_m != 0.0) {
    cos1 = 1.0 - omc;
    sin1 = std::sqrt(omc * (2.0 - omc)) * (down ? 1.0 : -1.0);
  }
  return point_at_boundary(a, z1 - z0, sin1, cos1);
}

// Where the segment leaving `node` in `layer` ends: the next layer boundary
// (in the heading direction, or back through the entry side after turning),
// or max_range.
Exit segment_exit(const RayNode& node, const SoundSpeedLayer& layer, double max_range_m) {
  const SegmentStart& a = node.seg;
  const double z0 = node.z_m;
  std::optional<SegmentPoint> hit;
  const bool horizontal_line = a.sin_t == 0.0 && a.kappa_per_m == 0.0;
  if (!horizontal_line) {
    // Heading: down when sin > 0, or level and curving down (kappa > 0).
    const bool down = a.sin_t > 0.0 || (a.sin_t == 0.0 && a.kappa_per_m > 0.0);
    const double z_ahead = down ? layer.z_bottom_m : layer.z_top_m;
    const double z_behind = down ? layer.z_top_m : layer.z_bottom_m;
    hit = meet_depth(a, z0, z_ahead, layer.c_at(z_ahead), down);
    if (!hit) hit = meet_depth(a, z0, z_behind, layer.c_at(z_behind), !down);
  }
  Exit out;
  if (hit && node.rho_m + hit->d_rho_m <= max_range_m) {
    out.point = *hit;
    out.at_boundary = true;
    return out;
  }
  out.point = point_at_range(a, std::fmax(0.0, max_range_m - node.rho_m));
  return out;
}

SegmentStart start_in_layer(const SoundSpeedLayer& layer, double p, double theta, double z) {
  SegmentStart s;
  s.theta_rad = theta;
  s.sin_t = std::sin(theta);
  s.cos_t = std::cos(theta);
  s.c_mps = layer.c_at(z);
  s.g_per_s = layer.gradient_per_s;
  s.kappa_per_m = -p * layer.gradient_per_s;
  return s;
}

// A level ray on a layer boundary belongs to the layer its curvature takes it into.
int starting_layer(const LayeredWater& water, double z, double sin_t) {
  if (sin_t != 0.0) return water.layer_at(z, sin_t > 0.0);
  const int above = water.layer_at(z, false);
  if (water.layers[static_cast<size_t>(above)].gradient_per_s > 0.0) return above;
  return water.layer_at(z, true);
}

}  // namespace

RayPath trace_ray(const LayeredWater& water, double source_z_m, double declination_rad,
                  const RayLimits& limits) {
  RayPath ray;
  trace_ray_into(water, source_z_m, declination_rad, limits, ray);
  return ray;
}

void trace_ray_into(const LayeredWater& water, double source_z_m, double declination_rad,
                    const RayLimits& limits, RayPath& ray) {
  ray.nodes.clear();
  ray.end = RayEnd::kRange;
  ray.declination_rad = declination_rad;
  RayNode node;
  node.z_m = source_z_m;
  node.z_unf_m = source_z_m;
  const double sin0 = std::sin(declination_rad);
  node.layer = starting_layer(water, source_z_m, sin0);
  const SoundSpeedLayer* layer = &water.layers[static_cast<size_t>(node.layer)];
  ray.p_s_per_m = std::cos(declination_rad) / layer->c_at(source_z_m);
  node.seg = start_in_layer(*layer, ray.p_s_per_m, declination_rad, source_z_m);
  int reflections = 0;
  while (true) {
    if (ray.nodes.size() >= kMaxNodes) throw std::logic_error("trace_ray: node limit reached");
    // A ray starting on a boundary and heading out of the water reflects at once.
    const bool at_surface = node.z_m <= 0.0 && node.seg.sin_t < 0.0;
    const bool at_bottom = node.z_m >= water.depth_m && node.seg.sin_t > 0.0;
    if (at_surface || at_bottom) {
      if (reflections == limits.max_reflections) {
        ray.end = RayEnd::kReflections;
        ray.nodes.push_back(node);
        return;
      }
      ++reflections;
      node.amplitude *= at_surface ? water.surface_reflection : water.bottom_reflection;
      (at_surface ? node.surface_bounces : node.bottom_bounces)++;
      node.unf_sign = -node.unf_sign;
      node.seg.theta_rad = -node.seg.theta_rad;
      node.seg.sin_t = -node.seg.sin_t;
      node.seg.kappa_per_m = -ray.p_s_per_m * layer->gradient_per_s;
      if (std::abs(node.amplitude) < limits.min_amplitude_fraction) {
        ray.end = RayEnd::kAmplitude;
        ray.nodes.push_back(node);
        return;
      }
    }
    ray.nodes.push_back(node);
    const Exit exit = segment_exit(node, *layer, limits.max_range_m);
    const SegmentPoint& e = exit.point;
    RayNode next = node;
    next.s_m += e.sigma_m;
    next.t_s += e.dt_s;
    next.rho_m += e.d_rho_m;
    next.z_m =
        exit.at_boundary ? (e.d_z_m > 0 ? layer->z_bottom_m : layer->z_top_m) : node.z_m + e.d_z_m;
    if (exit.at_boundary && e.d_z_m == 0.0)  // turned and left through the entry side
      next.z_m = node.z_m;
    next.z_unf_m += node.unf_sign * (next.z_m - node.z_m);
    if (turned(node.seg, e.sin_t)) ++next.turns;
    if (!exit.at_boundary) {
      next.seg.theta_rad = e.theta_rad;
      next.seg.sin_t = e.sin_t;
      next.seg.cos_t = e.cos_t;
      next.seg.c_mps = e.c_mps;
      ray.end = RayEnd::kRange;
      ray.nodes.push_back(next);
      return;
    }
    const bool down = e.sin_t > 0.0;
    const bool leaves_water = (next.z_m <= 0.0 && !down) || (next.z_m >= water.depth_m && down);
    if (!leaves_water) {
      next.layer = water.layer_at(next.z_m, down);
      layer = &water.layers[static_cast<size_t>(next.layer)];
    }
    next.seg = start_in_layer(*layer, ray.p_s_per_m, e.theta_rad, next.z_m);
    // Keep the exact direction from Snell's law rather than sin/cos of theta.
    next.seg.sin_t = e.sin_t;
    next.seg.cos_t = e.cos_t;
    node = next;
  }
}

size_t segment_at_range(const RayPath& ray, double rho_m) {
  // Range never decreases along a ray: binary search for the segment.
  const auto& n = ray.nodes;
  size_t lo = 0, hi = n.size() - 1;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (n[mid].rho_m <= rho_m ? lo : hi) = mid;
  }
  return lo;
}

RayAtRange ray_at_range(const RayPath& ray, double rho_m) {
  RayAtRange out;
  const auto& n = ray.nodes;
  if (n.empty() || rho_m < 0.0) return out;
  if (rho_m > n.back().rho_m) {
    const RayNode& e = n.back();
    if (ray.end == RayEnd::kRange || e.seg.cos_t <= 0.0) return out;
    const double extra_m = (rho_m - e.rho_m) / e.seg.cos_t;
    out.reached = out.extrapolated = true;
    out.z_unf_m = e.z_unf_m + e.unf_sign * e.seg.sin_t * extra_m;
    out.s_m = e.s_m + extra_m;
    out.t_s = e.t_s + extra_m / e.seg.c_mps;
    out.turns = e.turns;
    return out;
  }
  const size_t lo = segment_at_range(ray, rho_m);
  const RayNode& a = n[lo];
  if (a.seg.cos_t <= 0.0) return out;  // vertical: no range to speak of
  const SegmentPoint p = point_at_range(a.seg, rho_m - a.rho_m);
  out.reached = true;
  out.turns = a.turns + (turned(a.seg, p.sin_t) ? 1 : 0);
  out.z_unf_m = a.z_unf_m + a.unf_sign * p.d_z_m;
  out.t_s = a.t_s + p.dt_s;
  out.s_m = a.s_m + p.sigma_m;
  return out;
}

double ray_depth_at_range(const RayPath& ray, double rho_m) {
  const auto& n = ray.nodes;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (n.empty() || rho_m < 0.0) return kNaN;
  if (rho_m > n.back().rho_m) {
    const RayNode& e = n.back();
    if (ray.end == RayEnd::kRange || e.seg.cos_t <= 0.0) return kNaN;
    return e.z_unf_m + e.unf_sign * e.seg.sin_t / e.seg.cos_t * (rho_m - e.rho_m);
  }
  const size_t lo = segment_at_range(ray, rho_m);
  const RayNode& a = n[lo];
  if (a.seg.cos_t <= 0.0) return kNaN;
  const double d_rho = rho_m - a.rho_m;
  const double sin1 = std::fmax(-1.0, std::fmin(1.0, a.seg.sin_t + a.seg.kappa_per_m * d_rho));
  const double cos1 = cos_after_range(a.seg, d_rho);
  return a.z_unf_m + a.unf_sign * d_rho * (a.seg.sin_t + sin1) / (a.seg.cos_t + cos1);
}

namespace {

// Component along the leaving direction of (target - node), in the unfolded
// plane; it decreases through zero as the ray passes the target.
double ahead_m(const RayNode& a, double rho_m, double z_unf_m) {
  return a.seg.cos_t * (rho_m - a.rho_m) + a.unf_sign * a.seg.sin_t * (z_unf_m - a.z_unf_m);
}

}  // namespace

RayApproach closest_approach(const RayPath& ray, double rho_m, double z_unf_m) {
  RayApproach out;
  const auto& n = ray.nodes;
  if (n.size() < 2) return out;
  if (ahead_m(n.front(), rho_m, z_unf_m) <= 0.0) return out;
  if (ahead_m(n.back(), rho_m, z_unf_m) > 0.0) return out;
  size_t lo = 0, hi = n.size() - 1;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (ahead_m(n[mid], rho_m, z_unf_m) > 0.0 ? lo : hi) = mid;
  }
  const RayNode& a = n[lo];
  const double length_m = n[lo + 1].s_m - a.s_m;
  // Target in the segment's physical frame (z down from the node).
  const double px = rho_m - a.rho_m;
  const double pz = a.unf_sign * (z_unf_m - a.z_unf_m);
  double sigma = std::fmin(length_m, std::fmax(0.0, a.seg.cos_t * px + a.seg.sin_t * pz));
  SegmentPoint p = point_at_arclength(a.seg, sigma);
  if (a.seg.kappa_per_m != 0.0) {
    // Newton on h(sigma) = (P - X) . u, h' = -1 + kappa (P - X) . n.
    for (int it = 0; it < 4; ++it) {
      const double dx = px - p.d_rho_m, dz = pz - p.d_z_m;
      const double h = dx * p.cos_t + dz * p.sin_t;
      const double dh = -1.0 + a.seg.kappa_per_m * (-dx * p.sin_t + dz * p.cos_t);
      const double next = std::fmin(length_m, std::fmax(0.0, sigma - h / dh));
      if (std::abs(next - sigma) < 1e-12) break;
      sigma = next;
      p = point_at_arclength(a.seg, sigma);
    }
  }
  out.found = true;
  out.s_m = a.s_m + sigma;
  out.t_s = a.t_s + p.dt_s;
  out.miss_m = std::hypot(px - p.d_rho_m, pz - p.d_z_m);
  out.rho_m = a.rho_m + p.d_rho_m;
  out.c_mps = p.c_mps;
  out.amplitude = a.amplitude;
  out.surface_bounces = a.surface_bounces;
  out.bottom_bounces = a.bottom_bounces;
  out.turns = a.turns + (turned(a.seg, p.sin_t) ? 1 : 0);
  out.segment = lo;
  return out;
}

const RayNode* node_in_copy(const RayPath& ray, size_t from, int copy, double depth_m) {
  const auto& n = ray.nodes;
  const double lo = copy * depth_m, hi = (copy + 1) * depth_m;
  const auto inside = [&](size_t i) {
    const double a = n[i].z_unf_m, b = n[i + 1].z_unf_m;
    // Midpoint test: a segment never straddles a copy boundary (reflections are nodes).
    const double mid = 0.5 * (a + b);
    return mid >= lo && mid <= hi;
  };
  if (n.size() < 2) return nullptr;
  const size_t last = n.size() - 2;
  from = std::min(from, last);
  // The closest point is within a miss distance of the image: look nearby first.
  for (size_t step = 0; step <= last; ++step) {
    if (from >= step && inside(from - step)) return &n[from - step];
    if (from + step <= last && inside(from + step)) return &n[from + step];
    if (step > 64) break;
  }
  return nullptr;
}

}  // namespace lblcheck
