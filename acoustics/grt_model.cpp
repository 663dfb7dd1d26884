#include "acoustics/grt_model.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <utility>

#include "acoustics/internal/grt_coalesce.h"
#include "acoustics/internal/grt_geometry.h"
#include "acoustics/internal/ray_tube.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

constexpr const char* kGrtWhere = "grt";

// Time after the first eigen-ray within which the trigger is searched before
// falling back to every bundle, beyond its ramp: a few carrier cycles.
constexpr double kExtraCycles = 2.0;
// Margin between an eigen-ray's interpolated time and its rays' own delays.
constexpr double kWindowGuard_s = 1e-4;
// Newton on the launch angle: converged when the traced ray passes within
// kImageTolerance_m of the image (1e-13 s of travel time); an eigen-ray that
// ends further off than kImageAccept_m lies across a jump of the ray family.
constexpr int kMaxNewtonSteps = 60;
constexpr double kImageTolerance_m = 1e-10;
constexpr double kImageAccept_m = 1e-6;
// Golden-section steps locating a fold of the ray family between two fan
// intervals: 0.618^30 of two row spacings, 1e-8 rad.
constexpr int kFoldSearchSteps = 30;

double hav(double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return s * s;
}

}  // namespace

struct GrtModel::View {
  ReceiverView rx;
};

GrtModel::GrtModel(const Waveguide& water, const Vec3& source_end_m, double max_range_m,
                   const GrtOptions& options)
    : water_(make_layered_water(water)),
      source_(source_end_m),
      max_range_m_(max_range_m),
      options_(options),
      isovelocity_(water_.is_isovelocity()) {
  options_.require_valid(kGrtWhere);
  require_in_water(water_, source_end_m, kGrtWhere, "source_end_m");
  if (!std::isfinite(max_range_m) || max_range_m <= 0.0)
    throw InputError(kGrtWhere, "max_range_m", "the range to trace to must be finite and > 0");
  fan_ = make_fan(options_.fan, options_.spacing_rad());
  // One reflection more than the model keeps, so that the fan's unfolded
  // depths at any range bracket every image up to max_bounces.
  limits_.max_reflections = options_.max_bounces + 1;
  limits_.min_amplitude_fraction = options_.min_amplitude_fraction;
  limits_.max_range_m =
      trace_range_m(max_range_m, water_.depth_m, options_.max_bounces, options_.q_max_rad());
  rays_.reserve(fan_.rows.size());
  for (const FanRow& row : fan_.rows)
    rays_.push_back(trace_ray(water_, source_end_m.z(), row.declination_rad, limits_));
  const double half_pi = 0.5 * std::numbers::pi;
  vertical_[0] = trace_ray(water_, source_end_m.z(), -half_pi, limits_);
  vertical_[1] = trace_ray(water_, source_end_m.z(), half_pi, limits_);
}

GrtModel::View GrtModel::view(const Vec3& receiver_end_m) const {
  return {view_receiver(water_, source_, receiver_end_m, max_range_m_, options_.max_bounces,
                        kGrtWhere)};
}

std::vector<GrtModel::Candidate> GrtModel::find_candidates(const View& v) const {
  const double r = v.rx.range_m;
  const double zs = source_.z();
  const double depth = water_.depth_m;
  const auto& images = v.rx.images;
  std::vector<Candidate> out;
  const double half_pi = 0.5 * std::numbers::pi;
  if (r == 0.0) {
    // Straight below or above the source: the eigen-rays are vertical.
    for (size_t i = 0; i < images.size(); ++i) {
      const double z = images[i].z_unf_m;
      if (z == zs) continue;
      const double theta = z > zs ? half_pi : -half_pi;
      const RayApproach ca = closest_approach(vertical_[z > zs ? 1 : 0], 0.0, z);
      out.push_back({theta, theta, theta, 0.0, i, ca.found ? ca.t_s : 0.0});
    }
  } else {
    // Unfolded depth of every row at the receiver's range.
    std::vector<Sample> samples(rays_.size());
    for (size_t k = 0; k < rays_.size(); ++k) {
      Sample& sk = samples[k];
      sk.theta_rad = rays_[k].declination_rad;
      sk.ray = &rays_[k];
      sk.z_m = ray_depth_at_range(rays_[k], r);
    }
    std::deque<RayPath> extra;
    samples = resolve_folds(std::move(samples), r, extra);
    // An eigen-ray's time from a bracketing sample: its closest approach to
    // the image plus the curvature term (exact in isovelocity).
    const auto time_via = [&](const RayPath& ray, const ReceiverImage& im) {
      const RayApproach ca = closest_approach(ray, r, im.z_unf_m);
      if (!ca.found) return ray_at_range(ray, r).t_s;
      return ca.t_s + (std::hypot(ca.s_m, ca.miss_m) - ca.s_m) / ca.c_mps;
    };
    const auto image_index = [&](double z) {
      // images[i] lies in copy i - max_bounces, i.e. in [copy D, (copy + 1) D].
      return static_cast<long>(std::floor(z / depth)) + options_.max_bounces;
    };
    const long n_images = static_cast<long>(images.size());
    for (size_t k = 0; k + 1 < samples.size(); ++k) {
      const Sample& a = samples[k];
      const Sample& b = samples[k + 1];
      const double z0 = a.z_m, z1 = b.z_m;
      if (std::isnan(z0) || std::isnan(z1)) continue;
      const double lo = std::min(z0, z1), hi = std::max(z0, z1);
      const long i_lo = std::max(0L, image_index(lo)),
                 i_hi = std::min(n_images - 1, image_index(hi));
      for (long i = i_lo; i <= i_hi; ++i) {
        const ReceiverImage& im = images[static_cast<size_t>(i)];
        // Half-open so that an image exactly on a row is counted once.
        if (!((z0 <= im.z_unf_m && im.z_unf_m < z1) || (z1 < im.z_unf_m && im.z_unf_m <= z0)))
          continue;
        // Unfolded depth is linear in tan(declination) for a straight ray.
        const double f = (im.z_unf_m - z0) / (z1 - z0);
        const double u0 = std::tan(a.theta_rad);
        const double u1 = std::tan(b.theta_rad);
        // The earlier of the two rows' estimates (equal, and exact, in
        // isovelocity water): in a profile the eigen-ray's time lies between
        // them, and the trigger's window must not open after it.
        out.push_back({std::atan(u0 + f * (u1 - u0)), a.theta_rad, b.theta_rad, z0 - im.z_unf_m,
                       static_cast<size_t>(i),
                       isovelocity_ ? time_via(*(f < 0.5 ? a.ray : b.ray), im)
                                    : std::min(time_via(*a.ray, im), time_via(*b.ray, im))});
      }
    }
    const size_t n = rays_.size();
    const std::vector<double> z_at = {samples.front().z_m, samples.back().z_m};
    // Steeper than the steepest row: bracket with the vertical, where the
    // unfolded depth at range r is infinite: Z - zs is linear in tan.
    for (const bool down : {true, false}) {
      const size_t k = down ? n - 1 : 0;
      const double zk = z_at[down ? 1 : 0];
      if (std::isnan(zk)) continue;
      const double tan_k = std::tan(rays_[k].declination_rad);
      for (size_t i = 0; i < images.size(); ++i) {
        const ReceiverImage& im = images[i];
        const bool beyond = down ? im.z_unf_m > zk : im.z_unf_m < zk;
        if (!beyond) continue;
        const double theta = std::atan(tan_k * (im.z_unf_m - zs) / (zk - zs));
        out.push_back({theta, rays_[k].declination_rad, down ? half_pi : -half_pi, zk - im.z_unf_m,
                       i, time_via(rays_[k], im)});
      }
    }
  }
  std::sort(out.begin(), out.end(), [&](const Candidate& a, const Candidate& b) {
    if (a.time_s != b.time_s) return a.time_s < b.time_s;
    return images[a.image].copy < images[b.image].copy;
  });
  return out;
}

std::vector<GrtModel::Sample> GrtModel::resolve_folds(std::vector<Sample> rows, double r,
                                                      std::deque<RayPath>& extra) const {
  RayLimits limits = limits_;
  limits.max_range_m = r + ray_tube_margin_m(r);
  const auto sample_at = [&](double theta) {
    Sample m;
    m.theta_rad = theta;
    extra.push_back(trace_ray(water_, source_.z(), theta, limits));
    m.ray = &extra.back();
    m.z_m = ray_depth_at_range(*m.ray, r);
    return m;
  };
  // Straight rays never fold (and most profiles' rows have no fold at a
  // given range): nothing to insert.
  bool any_fold = false;
  for (size_t k = 1; k + 1 < rows.size() && !any_fold; ++k)
    any_fold = (rows[k].z_m - rows[k - 1].z_m) * (rows[k + 1].z_m - rows[k].z_m) < 0.0;
  if (!any_fold) return rows;
  std::vector<Sample> out;
  out.reserve(rows.size() + 4);
  for (size_t k = 0; k < rows.size(); ++k) {
    out.push_back(rows[k]);
    if (k == 0 || k + 1 >= rows.size()) continue;
    const double before = rows[k].z_m - rows[k - 1].z_m, after = rows[k + 1].z_m - rows[k].z_m;
    if (!(before * after < 0.0)) continue;
    // Row k is a local extremum of Z: the ray family folds back (a caustic)
    // between rows k - 1 and k + 1, and an image between Z_k and the fold's
    // own extremum has one eigen-ray on each side of it. Golden-section
    // search for the extremum, which then separates the two.
    const double sign = before > 0.0 ? 1.0 : -1.0;  // +1: a maximum
    constexpr double kGolden = 0.6180339887498949;
    double a = rows[k - 1].theta_rad, b = rows[k + 1].theta_rad;
    Sample c = sample_at(b - kGolden * (b - a)), d = sample_at(a + kGolden * (b - a));
    for (int it = 0; it < kFoldSearchSteps && !std::isnan(c.z_m) && !std::isnan(d.z_m); ++it) {
      if (sign * c.z_m > sign * d.z_m) {
        b = d.theta_rad;
        d = c;
        c = sample_at(b - kGolden * (b - a));
      } else {
        a = c.theta_rad;
        c = d;
        d = sample_at(a + kGolden * (b - a));
      }
    }
    const Sample best = sign * c.z_m > sign * d.z_m ? c : d;
    if (std::isnan(best.z_m)) continue;
    // Keep the samples ordered in launch angle.
    if (best.theta_rad < rows[k].theta_rad)
      out.insert(out.end() - 1, best);
    else
      out.push_back(best);
  }
  return out;
}

bool GrtModel::refine(const View& v, const Candidate& c, EigenRay& out) const {
  const ReceiverImage& im = v.rx.images[c.image];
  const double r = v.rx.range_m;
  out = EigenRay{};
  out.z_image_m = im.z_unf_m;
  out.copy = im.copy;
  RayPath ray;
  if (r == 0.0) {
    ray = vertical_[c.guess_rad > 0.0 ? 1 : 0];
    out.declination_rad = c.guess_rad;
  } else {
    // Newton on the launch angle, kept inside the fan's bracket (bisection
    // when a step leaves it): the unfolded depth at range r is smooth within
    // one branch of the ray family, with the exact derivative of the ray
    // tube. Across a shadow boundary, or between a ray that turns and one
    // that reflects, it jumps instead: the bracket shrinks onto the jump and
    // the miss stays, so the candidate is rejected.
    RayLimits limits = limits_;
    limits.max_range_m = r + ray_tube_margin_m(r);
    double lo = c.lo_rad, hi = c.hi_rad, theta = c.guess_rad;
    const bool lo_above = c.f_lo_m > 0.0;
    double miss = std::numeric_limits<double>::infinity();
    for (int it = 0; it < kMaxNewtonSteps; ++it) {
      ray = trace_ray(water_, source_.z(), theta, limits);
      const double f = ray_depth_at_range(ray, r) - im.z_unf_m;
      if (!std::isfinite(f)) return false;
      miss = std::abs(f);
      if (miss < kImageTolerance_m) break;
      ((f > 0.0) == lo_above ? lo : hi) = theta;
      const double step = f / unfolded_depth_derivative(ray, r);
      double next = theta - step;
      if (!std::isfinite(next) || !(next > std::min(lo, hi) && next < std::max(lo, hi)))
        next = 0.5 * (lo + hi);
      if (next == theta) break;
      theta = next;
    }
    if (!(miss < kImageAccept_m)) return false;
    out.declination_rad = theta;
  }
  const RayApproach ca = closest_approach(ray, r, im.z_unf_m);
  if (!ca.found) return false;
  const RayNode* in_copy = node_in_copy(ray, ca.segment, im.copy, water_.depth_m);
  // Reflections usually equal |copy|, but not after a turning point: a ray
  // that reflects at the bottom, turns below the surface and reflects at the
  // bottom again is back in copy 0 with two bounces.
  if (in_copy == nullptr || in_copy->bounces() > options_.max_bounces) return false;
  out.time_s = ca.t_s;
  out.path_m = ca.s_m;
  out.reflection = in_copy->amplitude;
  out.surface_bounces = in_copy->surface_bounces;
  out.bottom_bounces = in_copy->bottom_bounces;
  out.turns = ca.turns;
  if (r == 0.0) {
    out.spreading = vertical_ray_amplitude(water_, source_.z(), im.z_unf_m);
  } else {
    const RayAtRange at = ray_at_range(ray, r);
    if (!at.reached || at.extrapolated) return false;
    const RayTube tube = ray_tube_at_range(ray, r);
    if (!tube.valid) return false;
    out.time_s = at.t_s;
    out.path_m = at.s_m;
    out.turns = at.turns;
    out.spreading = tube.amplitude;
  }
  return true;
}

void GrtModel::add_bundle(const View& v, const EigenRay& eigen, Arrivals& out) const {
  const double q_max = options_.q_max_rad();
  const double hav_max = hav(q_max);
  const double tan2_max = std::tan(q_max) * std::tan(q_max) * (1.0 + 1e-9);
  const double omega0 = options_.solid_angle_per_ray_sr();
  const double r = v.rx.range_m;
  const double cos_e = std::cos(eigen.declination_rad);
  const size_t bundle_begin = out.size();
  double weight_sum = 0.0;  // sum of W dOmega / Omega_0 over the bundle's rays
  int first = 0, last = 0;
  fan_.rows_between(eigen.declination_rad - q_max, eigen.declination_rad + q_max, first, last);
  for (int k = first; k < last; ++k) {
    const FanRow& row = fan_.rows[static_cast<size_t>(k)];
    const RayPath& ray = rays_[static_cast<size_t>(k)];
    const double hav_dec = hav(row.declination_rad - eigen.declination_rad);
    const double room = hav_max - hav_dec;
    if (room < 0.0) continue;
    const double across = std::cos(row.declination_rad) * cos_e;
    // Azimuths m with hav(dec) + across hav(m step - azimuth) <= hav(q_max).
    long m_lo = 0, m_hi = row.azimuth_count - 1;
    if (across > room) {
      const double half_width = 2.0 * std::asin(std::sqrt(room / across));
      m_lo = static_cast<long>(std::ceil((v.rx.azimuth_rad - half_width) / row.azimuth_step_rad));
      m_hi = static_cast<long>(std::floor((v.rx.azimuth_rad + half_width) / row.azimuth_step_rad));
      if (m_hi - m_lo + 1 >= row.azimuth_count) {
        m_lo = 0;
        m_hi = row.azimuth_count - 1;
      }
    }
    const double phi0 = -v.rx.azimuth_rad;  // azimuth of m = 0 relative to the receiver's
    const double cell = row.cell_solid_angle_sr / omega0;
    double row_weight = 0.0;
    for (long m = m_lo; m <= m_hi; ++m) {
      const double dphi = phi0 + static_cast<double>(m) * row.azimuth_step_rad;
      const double hav_q = hav_dec + across * hav(dphi);
      if (hav_q > hav_max) continue;
      const double q = 2.0 * std::asin(std::sqrt(hav_q));
      const double w = options_.weight(q);
      if (w < options_.min_weight) continue;
      // The ray's vertical plane passes the receiver at range r cos(dphi),
      // offset sideways by r sin(dphi): the 3-D miss adds that offset.
      const double side = r * std::sin(dphi);
      const RayApproach ca = closest_approach(ray, r * std::cos(dphi), eigen.z_image_m);
      if (!ca.found) continue;  // a ray that stopped short is no part of the bundle
      const double miss2 = ca.miss_m * ca.miss_m + side * side;
      // The circle of reach seen from the source: a ray passing the receiver
      // further off than q_max subtends is not near it, whatever its launch
      // angle (refraction can spread neighbouring rays far apart); in
      // isovelocity water this is the same circle as q <= q_max.
      if (miss2 > tan2_max * ca.s_m * ca.s_m) continue;
      // The image's reflection coefficients, not those at the closest point:
      // for a receiver within a miss of a boundary, that point may lie just
      // across it, in the neighbouring image's copy.
      const RayNode* in_copy = node_in_copy(ray, ca.segment, eigen.copy, water_.depth_m);
      // Only rays with the eigen-ray's reflections are of its bundle.
      if (in_copy == nullptr || in_copy->surface_bounces != eigen.surface_bounces ||
          in_copy->bottom_bounces != eigen.bottom_bounces)
        continue;
      row_weight += w * cell;
      // The travel-time field is single-valued on a branch of the ray
      // family: every ray of the bundle, carried from its closest point to the
      // receiver on its own wavefront, arrives at the eigen-ray's time. (In
      // isovelocity water that is the spherical correction t_c + (sqrt(s^2 +
      // d^2) - s) / c; in a profile a paraxial extrapolation would only add
      // its third-order error, tens of microseconds at 150 m.)
      Arrival a;
      a.time_s = eigen.time_s;
      a.path_m = eigen.path_m;
      a.amplitude = in_copy->amplitude * w * cell * eigen.spreading;
      a.surface_bounces = in_copy->surface_bounces;
      a.bottom_bounces = in_copy->bottom_bounces;
      out.push_back(a);
    }
    weight_sum += row_weight;
  }
  if (options_.normalize_weights && weight_sum > 0.0) {
    // The paper's "the sum of the rays weighted around the eigen-ray is
    // unity", made exact: this removes the fan's quadrature error (up to 9 %
    // for eigen-rays near the vertical, see docs/grt.md).
    for (size_t i = bundle_begin; i < out.size(); ++i) out[i].amplitude /= weight_sum;
  }
}

std::vector<EigenRay> GrtModel::eigen_rays(const Vec3& receiver_end_m) const {
  const View v = view(receiver_end_m);
  std::vector<EigenRay> out;
  EigenRay e;
  for (const Candidate& c : find_candidates(v))
    if (refine(v, c, e)) out.push_back(e);
  std::sort(out.begin(), out.end(), [](const EigenRay& a, const EigenRay& b) {
    if (a.time_s != b.time_s) return a.time_s < b.time_s;
    return a.copy < b.copy;
  });
  return out;
}

Arrivals GrtModel::contributions(const Vec3& receiver_end_m) const {
  const View v = view(receiver_end_m);
  Arrivals out;
  EigenRay e;
  for (const Candidate& c : find_candidates(v))
    if (refine(v, c, e)) add_bundle(v, e, out);
  std::stable_sort(out.begin(), out.end(),
                   [](const Arrival& a, const Arrival& b) { return a.time_s < b.time_s; });
  return out;
}

Arrivals GrtModel::arrivals(const Vec3& receiver_end_m) const {
  return coalesce_arrivals(contributions(receiver_end_m), options_.coalesce_tolerance_s);
}

TriggerResult GrtModel::trigger(const Vec3& receiver_end_m, const ToneBurst& tone,
                                double level) const {
  require_usable_tone(tone, kGrtWhere);
  const View v = view(receiver_end_m);
  const std::vector<Candidate> candidates = find_candidates(v);
  // Any bundle left out starts after cutoff + guard - (its spread) > cutoff,
  // so a trigger found before cutoff is the one the full signal gives. The
  // window opens at the first candidate that is a real eigen-ray.
  double cutoff_s = std::numeric_limits<double>::infinity();
  Arrivals early;
  size_t used = 0;
  EigenRay e;
  for (; used < candidates.size() && candidates[used].time_s < cutoff_s + kWindowGuard_s; ++used) {
    if (!refine(v, candidates[used], e)) continue;
    if (!std::isfinite(cutoff_s))
      cutoff_s = e.time_s + (tone.ramp_cycles + kExtraCycles) / tone.frequency_hz;
    add_bundle(v, e, early);
  }
  const TriggerResult t = detect_trigger(
      coalesce_arrivals(std::move(early), options_.coalesce_tolerance_s), tone, level);
  if (used == candidates.size() || (t.replied && t.time_s < cutoff_s)) return t;
  Arrivals all;
  for (const Candidate& c : candidates)
    if (refine(v, c, e)) add_bundle(v, e, all);
  return detect_trigger(coalesce_arrivals(std::move(all), options_.coalesce_tolerance_s), tone,
                        level);
}

}  // namespace lblcheck
