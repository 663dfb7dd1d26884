#include "acoustics/slope_grt.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "acoustics/wedge_images.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

constexpr const char* kSlopeGrtWhere = "grt (sloping bottom)";
// Newton stops when the ray passes within this of the receiver.
constexpr double kMissTolerance_m = 1e-9;
constexpr int kMaxNewtonSteps = 30;
// Launch-angle step of the finite-difference Jacobian (radians).
constexpr double kAngleStep_rad = 1e-6;
// The declinations tried about an isovelocity launch direction that does
// not follow its sequence in the profile.
constexpr double kStartScanStep_rad = 0.004;
constexpr int kStartScanSteps = 25;
// As GrtModel::trigger: the window is the first eigen-ray's ramp plus two
// cycles, and a guard.
constexpr double kExtraCycles = 2.0;
constexpr double kWindowGuard_s = 1e-4;

// The reflection sequence of the image with n reflections, surface or
// bottom first: the surface reflections on each leg between bottom ones.
std::vector<int> legs_of(int n, bool surface_first) {
  std::vector<int> legs{0};
  for (int j = 1; j <= n; ++j) {
    const bool surface = (j % 2 == 1) == surface_first;
    if (surface)
      ++legs.back();
    else
      legs.push_back(0);
  }
  return legs;
}

// The flat waveguide at the tilted bottom's depth under the source.
Waveguide flat_under(const Waveguide& water, const Vec3& source) {
  Waveguide flat = water;
  if (water.bathymetry) flat.depth_m = water.bathymetry->plane.depth_at(source.x(), source.y());
  flat.bathymetry.reset();
  return flat;
}

GrtOptions vertical_options() {
  GrtOptions o;
  o.max_bounces = 1;  // direct and surface-reflected
  return o;
}

// A boundary's reflection coefficient once per bounce, multiplied in turn.
double bounce_product(double reflection, int bounces) {
  double r = 1.0;
  for (int i = 0; i < bounces; ++i) r *= reflection;
  return r;
}

}  // namespace

SlopeGrtModel::SlopeGrtModel(const Waveguide& water, const Vec3& source_end_m, double max_range_m,
                             int max_bounces)
    : water_(water),
      tracer_(water, source_end_m, max_range_m),
      vertical_(flat_under(water, source_end_m), source_end_m, 1.0, vertical_options()),
      max_bounces_(max_bounces) {
  if (max_bounces < 0 || max_bounces > 1000)
    throw InputError(kSlopeGrtWhere, "max_bounces",
                     "must be in [0, 1000], got " + std::to_string(max_bounces));
  const double bottom_m = tracer_.bottom().depth_at(source_end_m.x(), source_end_m.y());
  if (!source_end_m.allFinite() || source_end_m.z() < 0.0 || source_end_m.z() > bottom_m)
    throw InputError(kSlopeGrtWhere, "source_end_m", "the source must be in the water");
  c_max_mps_ = tracer_.max_speed_mps();
}

std::vector<SlopeGrtModel::Candidate> SlopeGrtModel::candidates(const Vec3& r) const {
  const Vec3& s = tracer_.source();
  const double bottom_m = tracer_.bottom().depth_at(r.x(), r.y());
  if (!r.allFinite() || r.z() < 0.0 || r.z() > bottom_m)
    throw InputError(kSlopeGrtWhere, "receiver_end_m", "the receiver must be in the water");
  if ((r - s).norm() < 1e-9) throw InputError(kSlopeGrtWhere, "receiver_end_m", "on the source");
  thread_local std::vector<WedgeImage> images;
  wedge_images_into(tracer_.bottom(), s, r, max_bounces_, images);
  std::vector<Candidate> out;
  for (size_t i = 0; i < images.size(); ++i) {
    const WedgeImage& w = images[i];
    if (!w.valid) continue;
    const int n = static_cast<int>((i + 1) / 2);
    Candidate c;
    c.surface_per_leg = legs_of(n, i % 2 == 1);
    c.first_point_end_m = w.first_point_end_m;
    // Any path meeting the boundaries in this order unfolds to a curve from
    // the image to the receiver: no shorter than the straight line.
    c.earliest_s = w.path_m / c_max_mps_;
    c.surface_bounces = w.surface_bounces;
    c.bottom_bounces = w.bottom_bounces;
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.earliest_s < b.earliest_s;
  });
  return out;
}

bool SlopeGrtModel::refine(const Candidate& c, const Vec3& r, SlopeEigenRay& out) const {
  const Vec3 d = (c.first_point_end_m - tracer_.source()).normalized();
  if (!(std::hypot(d.x(), d.y()) > 1e-9)) {
    // Vertical: no azimuth to solve for; the flat tracer's ray, which a
    // tilted bottom does not meet (a bottom reflection is never vertical).
    if (c.bottom_bounces != 0) return false;
    for (const EigenRay& f : vertical_.eigen_rays(r)) {
      if (f.bottom_bounces != 0 || f.surface_bounces != c.surface_bounces) continue;
      out.time_s = f.time_s;
      out.path_m = f.path_m;
      out.spreading = f.spreading;
      out.reflection = f.reflection;
      out.surface_bounces = f.surface_bounces;
      out.bottom_bounces = 0;
      out.declination_rad = f.declination_rad;
      out.azimuth_rad = 0.0;
      return true;
    }
    return false;
  }
  Eigen::Vector2d x(std::atan2(d.z(), std::hypot(d.x(), d.y())), std::atan2(d.y(), d.x()));
  const auto shoot = [&](const Eigen::Vector2d& a) {
    return tracer_.shoot(a(0), a(1), c.surface_per_leg, r);
  };
  const auto miss = [](const SlopeShot& s) { return Eigen::Vector2d(s.lateral_m, s.depth_miss_m); };
  const auto jacobian = [&](const Eigen::Vector2d& a, const SlopeShot& at, Eigen::Matrix2d& j) {
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d b = a;
      b(k) += kAngleStep_rad;
      const SlopeShot s = shoot(b);
      if (!s.valid) return false;
      j.col(k) = (miss(s) - miss(at)) / kAngleStep_rad;
    }
    return true;
  };
  SlopeShot shot = shoot(x);
  // Refraction can turn the isovelocity launch direction onto another
  // sequence (a steep ray meeting a boundary one leg early): then start from
  // the nearest declination, within 0.1 rad, that follows the sequence.
  for (int k = 1; k <= kStartScanSteps && !shot.valid; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector2d y(x(0) + sign * k * kStartScanStep_rad, x(1));
      const SlopeShot s = shoot(y);
      if (s.valid) {
        x = y, shot = s;
        break;
      }
    }
  }
  if (!shot.valid) return false;
  Eigen::Matrix2d j;
  bool converged = miss(shot).norm() < kMissTolerance_m;
  // Newton with Broyden's rank-one updates of the finite-difference
  // Jacobian (one shot per step), recomputed when a step does not help.
  if (!converged && !jacobian(x, shot, j)) return false;
  bool fresh = true;
  for (int step = 0; step < kMaxNewtonSteps && !converged; ++step) {
    const double det = j.determinant();
    bool improved = false;
    if (std::abs(det) > 0.0 && std::isfinite(det)) {
      Eigen::Vector2d delta = -j.inverse() * miss(shot);
      for (int halving = 0; halving < 12 && !improved; ++halving, delta *= 0.5) {
        const SlopeShot next = shoot(x + delta);
        if (next.valid && miss(next).norm() < miss(shot).norm()) {
          j += (miss(next) - miss(shot) - j * delta) * delta.transpose() / delta.squaredNorm();
          x += delta;
          shot = next;
          improved = true;
        }
      }
    }
    if (!improved) {
      if (fresh || !jacobian(x, shot, j)) return false;
      fresh = true;
      continue;
    }
    fresh = false;
    converged = miss(shot).norm() < kMissTolerance_m;
  }
  if (!converged) return false;
  // The tube's Jacobian by central differences (second-order accurate).
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d plus = x, minus = x;
    plus(k) += kAngleStep_rad;
    minus(k) -= kAngleStep_rad;
    const SlopeShot a = shoot(plus), b = shoot(minus);
    if (!a.valid || !b.valid) return false;
    j.col(k) = (miss(a) - miss(b)) / (2.0 * kAngleStep_rad);
  }
  // Ray tube: the launch solid angle cos(theta0) dtheta dphi over the tube's
  // cross-section |det J| cos(theta_r) (J: the miss in the plane across the
  // last leg per launch angle), with the speed ratio of the flat model's
  // A = 1 / sqrt(rho |dZ/dtheta0|) (equal to it by Snell's law).
  const double tube = std::abs(j.determinant()) * shot.cos_at_receiver;
  if (!(tube > 0.0)) return false;
  out.time_s = shot.time_s;
  out.path_m = shot.path_m;
  out.spreading = std::sqrt(shot.c_at_receiver_mps / tracer_.c_at(tracer_.source().z()) *
                            std::cos(x(0)) / tube);
  out.reflection = bounce_product(water_.surface_reflection, c.surface_bounces) *
                   bounce_product(water_.bottom_reflection, c.bottom_bounces);
  out.surface_bounces = c.surface_bounces;
  out.bottom_bounces = c.bottom_bounces;
  out.declination_rad = x(0);
  out.azimuth_rad = x(1);
  return true;
}

std::vector<SlopeEigenRay> SlopeGrtModel::eigen_rays(const Vec3& r) const {
  std::vector<SlopeEigenRay> out;
  SlopeEigenRay e;
  for (const Candidate& c : candidates(r))
    if (refine(c, r, e)) out.push_back(e);
  std::stable_sort(out.begin(), out.end(), [](const SlopeEigenRay& a, const SlopeEigenRay& b) {
    return a.time_s < b.time_s;
  });
  return out;
}

Arrival SlopeGrtModel::arrival(const SlopeEigenRay& e) const {
  Arrival a;
  a.time_s = e.time_s;
  a.path_m = e.path_m;
  a.amplitude = e.reflection * e.spreading;
  a.surface_bounces = e.surface_bounces;
  a.bottom_bounces = e.bottom_bounces;
  return a;
}

Arrivals SlopeGrtModel::arrivals(const Vec3& r) const {
  Arrivals out;
  for (const SlopeEigenRay& e : eigen_rays(r)) out.push_back(arrival(e));
  return out;
}

TriggerResult SlopeGrtModel::trigger(const Vec3& r, const ToneBurst& tone, double level) const {
  require_usable_tone(tone, kSlopeGrtWhere);
  const std::vector<Candidate> cs = candidates(r);
  const auto by_time = [](const Arrival& a, const Arrival& b) { return a.time_s < b.time_s; };
  Arrivals arrivals;
  size_t used = 0;
  SlopeEigenRay e;
  // Every candidate that can start before `horizon_s` is refined; a trigger
  // found before the next unrefined candidate's earliest time is the one
  // the full signal gives (arrivals starting later cannot change V before).
  // The first horizon is the first eigen-ray's ramp (plus two cycles and a
  // guard); then the trigger found so far or, while none is, one window
  // past the next candidate's earliest time: the later, many-leg sequences,
  // the costliest to refine, are refined only when nothing earlier triggers.
  const double window_s = (tone.ramp_cycles + kExtraCycles) / tone.frequency_hz + kWindowGuard_s;
  double horizon_s = std::numeric_limits<double>::infinity();
  while (true) {
    for (; used < cs.size() && cs[used].earliest_s < horizon_s; ++used) {
      if (!refine(cs[used], r, e)) continue;
      if (arrivals.empty()) horizon_s = e.time_s + window_s;
      arrivals.push_back(arrival(e));
    }
    std::stable_sort(arrivals.begin(), arrivals.end(), by_time);
    const TriggerResult t = detect_trigger(arrivals, tone, level);
    if (used == cs.size()) return t;
    const double next_s = cs[used].earliest_s;
    if (t.replied && t.time_s < next_s) return t;
    horizon_s = t.replied ? t.time_s : next_s + window_s;
    if (horizon_s <= next_s) horizon_s = next_s + 1e-12;  // at least one more candidate
  }
}

}  // namespace lblcheck
