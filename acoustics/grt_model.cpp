#include "acoustics/grt_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "acoustics/internal/grt_coalesce.h"
#include "acoustics/internal/grt_geometry.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

constexpr const char* kWhere = "grt";

// Time after the first eigen-ray within which the trigger is searched before
// falling back to every bundle, beyond its ramp: a few carrier cycles.
constexpr double kExtraCycles = 2.0;
// Margin between an eigen-ray's interpolated time and its rays' own delays.
constexpr double kWindowGuard_s = 1e-4;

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
      options_(options) {
  options_.require_valid(kWhere);
  require_in_water(water_, source_end_m, kWhere, "source_end_m");
  if (!std::isfinite(max_range_m) || max_range_m <= 0.0)
    throw InputError(kWhere, "max_range_m", "the range to trace to must be finite and > 0");
  fan_ = make_fan(options_.fan, options_.spacing_rad());
  RayLimits limits;
  // One reflection more than the model keeps, so that the fan's unfolded
  // depths at any range bracket every image up to max_bounces.
  limits.max_reflections = options_.max_bounces + 1;
  limits.min_amplitude_fraction = options_.min_amplitude_fraction;
  limits.max_range_m =
      trace_range_m(max_range_m, water_.depth_m, options_.max_bounces, options_.q_max_rad());
  rays_.reserve(fan_.rows.size());
  for (const FanRow& row : fan_.rows)
    rays_.push_back(trace_ray(water_, source_end_m.z(), row.declination_rad, limits));
}

GrtModel::View GrtModel::view(const Vec3& receiver_end_m) const {
  return {
      view_receiver(water_, source_, receiver_end_m, max_range_m_, options_.max_bounces, kWhere)};
}

std::vector<EigenRay> GrtModel::find_eigen_rays(const View& v) const {
  const double r = v.rx.range_m;
  const double zs = source_.z();
  const double depth = water_.depth_m;
  const auto& images = v.rx.images;
  std::vector<EigenRay> out;
  const auto add = [&](double theta, const ReceiverImage& im, double t) {
    out.push_back({theta, im.z_unf_m, im.copy, t});
  };
  const double half_pi = 0.5 * std::numbers::pi;
  if (r == 0.0) {
    // Straight below or above the source: the eigen-rays are vertical.
    for (const auto& im : images) {
      if (im.z_unf_m == zs) continue;
      const bool down = im.z_unf_m > zs;
      const RayPath& ray = down ? rays_.back() : rays_.front();
      const RayApproach ca = closest_approach(ray, 0.0, im.z_unf_m);
      const double t =
          ca.found ? ca.t_s + (std::hypot(ca.s_m, ca.miss_m) - ca.s_m) / ca.c_mps : 0.0;
      add(down ? half_pi : -half_pi, im, t);
    }
  } else {
    // Unfolded depth of every row at the receiver's range.
    const size_t n = rays_.size();
    std::vector<double> z_at(n);
    for (size_t k = 0; k < n; ++k) z_at[k] = ray_depth_at_range(rays_[k], r);
    // An eigen-ray's time from the nearer bracketing row: its closest
    // approach to the image plus the curvature term (exact in isovelocity).
    const auto time_via = [&](size_t k, const ReceiverImage& im) {
      const RayApproach ca = closest_approach(rays_[k], r, im.z_unf_m);
      if (!ca.found) return ray_at_range(rays_[k], r).t_s;
      return ca.t_s + (std::hypot(ca.s_m, ca.miss_m) - ca.s_m) / ca.c_mps;
    };
    const auto image_index = [&](double z) {
      // images[i] lies in copy i - max_bounces, i.e. in [copy D, (copy + 1) D].
      return static_cast<long>(std::floor(z / depth)) + options_.max_bounces;
    };
    const long n_images = static_cast<long>(images.size());
    for (size_t k = 0; k + 1 < n; ++k) {
      const double z0 = z_at[k], z1 = z_at[k + 1];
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
        const double u0 = std::tan(rays_[k].declination_rad);
        const double u1 = std::tan(rays_[k + 1].declination_rad);
        add(std::atan(u0 + f * (u1 - u0)), im, time_via(f < 0.5 ? k : k + 1, im));
      }
    }
    // Steeper than the steepest row: bracket with the vertical, where the
    // unfolded depth at range r is infinite: Z - zs is linear in tan.
    for (const bool down : {true, false}) {
      const size_t k = down ? n - 1 : 0;
      const double zk = z_at[k];
      if (std::isnan(zk)) continue;
      const double tan_k = std::tan(rays_[k].declination_rad);
      for (const auto& im : images) {
        const bool beyond = down ? im.z_unf_m > zk : im.z_unf_m < zk;
        if (!beyond) continue;
        const double theta = std::atan(tan_k * (im.z_unf_m - zs) / (zk - zs));
        add(theta, im, time_via(k, im));
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const EigenRay& a, const EigenRay& b) {
    if (a.time_s != b.time_s) return a.time_s < b.time_s;
    return a.copy < b.copy;
  });
  return out;
}

void GrtModel::add_bundle(const View& v, const EigenRay& eigen, Arrivals& out) const {
  const double q_max = options_.q_max_rad();
  const double hav_max = hav(q_max);
  const double tan2_max = std::tan(q_max) * std::tan(q_max) * (1.0 + 1e-9);
  const double omega0 = options_.solid_angle_per_ray_sr();
  const double r = v.rx.range_m;
  const double cos_e = std::cos(eigen.declination_rad);
  const size_t bundle_begin = out.size();
  double weight_sum = 0.0;  // sum of W dOmega / Omega_0 over the circle of reach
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
      if (!ca.found) {
        row_weight += w * cell;  // a ray that stopped short: its weight is missing
        continue;
      }
      const double miss2 = ca.miss_m * ca.miss_m + side * side;
      // The circle of reach seen from the source: a ray passing the receiver
      // further off than q_max subtends is not near it, whatever its launch
      // angle (refraction can spread neighbouring rays far apart); in
      // isovelocity water this is the same circle as q <= q_max.
      if (miss2 > tan2_max * ca.s_m * ca.s_m) continue;
      row_weight += w * cell;
      // The image's reflection coefficients, not those at the closest point:
      // for a receiver within a miss of a boundary, that point may lie just
      // across it, in the neighbouring image's copy.
      const RayNode* in_copy = node_in_copy(ray, ca.segment, eigen.copy, water_.depth_m);
      if (in_copy == nullptr || in_copy->bounces() > options_.max_bounces) continue;
      // The wavefront through the closest point is (locally) a sphere of
      // radius s about the source: the receiver, miss d off the ray, lies on
      // the one of radius sqrt(s^2 + d^2), (sqrt(s^2 + d^2) - s) / c later:
      // d^2 / (2 c s) for d << s, exact in isovelocity water.
      const double s_eff = std::sqrt(ca.s_m * ca.s_m + miss2);
      Arrival a;
      a.time_s = ca.t_s + (s_eff - ca.s_m) / ca.c_mps;
      a.path_m = s_eff;
      a.amplitude = in_copy->amplitude * w * cell / s_eff;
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
  return find_eigen_rays(view(receiver_end_m));
}

Arrivals GrtModel::contributions(const Vec3& receiver_end_m) const {
  const View v = view(receiver_end_m);
  Arrivals out;
  for (const EigenRay& e : find_eigen_rays(v)) add_bundle(v, e, out);
  std::stable_sort(out.begin(), out.end(),
                   [](const Arrival& a, const Arrival& b) { return a.time_s < b.time_s; });
  return out;
}

Arrivals GrtModel::arrivals(const Vec3& receiver_end_m) const {
  return coalesce_arrivals(contributions(receiver_end_m), options_.coalesce_tolerance_s);
}

TriggerResult GrtModel::trigger(const Vec3& receiver_end_m, const ToneBurst& tone,
                                double level) const {
  require_usable_tone(tone, kWhere);
  const View v = view(receiver_end_m);
  const std::vector<EigenRay> eigen = find_eigen_rays(v);
  if (eigen.empty()) return detect_trigger({}, tone, level);
  // Any bundle left out starts after cutoff + guard - (its spread) > cutoff,
  // so a trigger found before cutoff is the one the full signal gives.
  const double cutoff_s =
      eigen.front().time_s + (tone.ramp_cycles + kExtraCycles) / tone.frequency_hz;
  Arrivals early;
  size_t used = 0;
  for (; used < eigen.size() && eigen[used].time_s < cutoff_s + kWindowGuard_s; ++used)
    add_bundle(v, eigen[used], early);
  const TriggerResult t = detect_trigger(
      coalesce_arrivals(std::move(early), options_.coalesce_tolerance_s), tone, level);
  if (used == eigen.size() || (t.replied && t.time_s < cutoff_s)) return t;
  Arrivals all;
  for (const EigenRay& e : eigen) add_bundle(v, e, all);
  return detect_trigger(coalesce_arrivals(std::move(all), options_.coalesce_tolerance_s), tone,
                        level);
}

}  // namespace lblcheck
