#include "replies/arrivals_grid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <string>
#include <tuple>

namespace lblcheck {
namespace {

// The indices that sort `values`.
std::vector<std::size_t> sorted_order(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  return order;
}

// A phase within kArrivalsPhaseToleranceDeg of a multiple of 180 degrees is
// the ray's sign (exactly what the image method's reflection coefficients
// give); any other is kept as the carrier's phase. Returns {sign, phase_rad}.
std::pair<double, double> sign_and_phase(double phase_deg) {
  const double half_turns = std::round(phase_deg / 180.0);
  if (std::abs(phase_deg - 180.0 * half_turns) <= kArrivalsPhaseToleranceDeg)
    return {std::fmod(std::abs(half_turns), 2.0) == 0.0 ? 1.0 : -1.0, 0.0};
  return {1.0, std::remainder(phase_deg, 360.0) * std::numbers::pi / 180.0};
}

// Packs a family: bounce counts (< 2^18 each, the reader bounds them to
// 100000), the launch direction (0: implied by the counts, 1 up, 2 down) and
// the rank among rays of the same counts and direction (< 2^23).
std::uint64_t family_key(int top, int bottom, int direction, std::size_t rank) {
  return (static_cast<std::uint64_t>(top) << 43) | (static_cast<std::uint64_t>(bottom) << 25) |
         (static_cast<std::uint64_t>(direction) << 23) | static_cast<std::uint64_t>(rank);
}

struct Bracket {
  std::size_t lo = 0, hi = 0;
  double w_hi = 0.0;  // weight of `hi`; 1 - w_hi that of `lo`
};

// Where x falls among sorted `v`, the weight linear in x^2 (ranges) or x.
std::optional<Bracket> bracket(const std::vector<double>& v, double x, bool in_squares) {
  if (!std::isfinite(x) || x < v.front() - kArrivalsGridToleranceM ||
      x > v.back() + kArrivalsGridToleranceM)
    return std::nullopt;
  x = std::clamp(x, v.front(), v.back());
  if (v.size() == 1) return Bracket{};
  const std::size_t hi = std::min<std::size_t>(
      v.size() - 1, static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin()));
  const std::size_t lo = hi - 1;
  const auto f = [&](double t) { return in_squares ? t * t : t; };
  Bracket b{lo, hi, (f(x) - f(v[lo])) / (f(v[hi]) - f(v[lo]))};
  if (b.w_hi >= 1.0) b = Bracket{hi, hi, 0.0};
  return b;
}

}  // namespace

ArrivalsGrid::ArrivalsGrid(const BellhopArrivals& file, std::size_t source_index)
    : source_depth_m_(file.source_depths_m.at(source_index)) {
  const double omega_rad_s = 2.0 * std::numbers::pi * file.frequency_hz;
  const std::vector<std::size_t> depth_order = sorted_order(file.receiver_depths_m);
  const std::vector<std::size_t> range_order = sorted_order(file.receiver_ranges_m);
  for (const std::size_t d : depth_order) depths_m_.push_back(file.receiver_depths_m[d]);
  for (const std::size_t r : range_order) ranges_m_.push_back(file.receiver_ranges_m[r]);
  rays_.reserve(depth_order.size() * range_order.size());
  for (const std::size_t d : depth_order) {
    for (const std::size_t r : range_order) {
      std::vector<BellhopArrival> in = file.at(source_index, d, r);
      std::stable_sort(in.begin(), in.end(), [](const BellhopArrival& a, const BellhopArrival& b) {
        return a.delay_s < b.delay_s;
      });
      std::map<std::tuple<int, int, int>, std::size_t> seen;  // family -> rays so far
      std::vector<Ray> out;
      out.reserve(in.size());
      for (const BellhopArrival& a : in) {
        const int direction = (a.top_bounces == a.bottom_bounces && a.top_bounces > 0)
                                  ? (a.source_angle_deg < 0.0 ? 1 : 2)
                                  : 0;
        const std::size_t rank = seen[{a.top_bounces, a.bottom_bounces, direction}]++;
        Ray ray;
        ray.family = family_key(a.top_bounces, a.bottom_bounces, direction, rank);
        ray.time_s = a.delay_s;
        const auto [sign, phase_rad] = sign_and_phase(a.phase_deg);
        ray.amplitude = sign * a.amplitude * std::exp(omega_rad_s * a.delay_imag_s);
        ray.phase_rad = phase_rad;
        ray.surface_bounces = a.top_bounces;
        ray.bottom_bounces = a.bottom_bounces;
        out.push_back(ray);
      }
      rays_.push_back(std::move(out));
    }
  }
}

std::optional<Arrivals> ArrivalsGrid::at(double range_m, double depth_m,
                                         double sound_speed_mps) const {
  const std::optional<Bracket> r = bracket(ranges_m_, range_m, true);
  const std::optional<Bracket> z = bracket(depths_m_, depth_m, false);
  if (!r || !z) return std::nullopt;

  struct Corner {
    std::size_t depth, range;
    double weight;
  };
  std::vector<Corner> corners;
  for (const auto& [d, wd] : {std::pair{z->lo, 1.0 - z->w_hi}, std::pair{z->hi, z->w_hi}})
    for (const auto& [g, wg] : {std::pair{r->lo, 1.0 - r->w_hi}, std::pair{r->hi, r->w_hi}})
      if (wd * wg > 0.0) corners.push_back({d, g, wd * wg});
  const auto to_arrival = [](const Ray& ray, double time_s, double amplitude) {
    Arrival a;
    a.time_s = time_s;
    a.amplitude = amplitude;
    a.phase_rad = ray.phase_rad;
    a.surface_bounces = ray.surface_bounces;
    a.bottom_bounces = ray.bottom_bounces;
    return a;
  };
  Arrivals out;
  if (corners.size() == 1) {  // on a receiver: its rays as written
    for (const Ray& ray : rays(corners[0].depth, corners[0].range))
      out.push_back(to_arrival(ray, ray.time_s, ray.amplitude));
    return out;
  }
  std::size_t nearest = 0;
  for (std::size_t c = 1; c < corners.size(); ++c)
    if (corners[c].weight > corners[nearest].weight) nearest = c;
  // (z - z0)(z1 - z) between two receiver depths: what the linear
  // interpolation over depth adds to a straight ray's delay^2 (times c^2)
  // and to its 1/amplitude^2 (times B^2), taken off again below.
  const double span_m = depths_m_[z->hi] - depths_m_[z->lo];
  const double depth_gap_m2 = z->w_hi * (1.0 - z->w_hi) * span_m * span_m;
  const bool curve = depth_gap_m2 > 0.0 && std::isfinite(sound_speed_mps) && sound_speed_mps > 0.0;

  struct Entry {
    std::uint64_t family;
    std::size_t corner;
    const Ray* ray;
  };
  std::vector<Entry> entries;
  for (std::size_t c = 0; c < corners.size(); ++c)
    for (const Ray& ray : rays(corners[c].depth, corners[c].range))
      entries.push_back({ray.family, c, &ray});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.family, a.corner) < std::tie(b.family, b.corner);
  });
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i;
    const Ray* at_nearest = nullptr;
    while (j < entries.size() && entries[j].family == entries[i].family) {
      if (entries[j].corner == nearest) at_nearest = entries[j].ray;
      ++j;
    }
    if (j - i == corners.size()) {
      double t2 = 0.0, inverse_a2 = 0.0, linear_a = 0.0;
      bool zero_amplitude = false;
      for (std::size_t k = i; k < j; ++k) {
        const double w = corners[entries[k].corner].weight;
        const Ray& ray = *entries[k].ray;
        t2 += w * ray.time_s * ray.time_s;
        linear_a += w * std::abs(ray.amplitude);
        if (ray.amplitude == 0.0) {
          zero_amplitude = true;
        } else {
          inverse_a2 += w / (ray.amplitude * ray.amplitude);
        }
      }
      if (curve) {
        const double c2 = sound_speed_mps * sound_speed_mps;
        // B, the ray's product of reflection coefficients: |A| R = |A| c t.
        const double b = at_nearest->amplitude * sound_speed_mps * at_nearest->time_s;
        if (t2 - depth_gap_m2 / c2 > 0.0) t2 -= depth_gap_m2 / c2;
        if (!zero_amplitude && b != 0.0 && inverse_a2 - depth_gap_m2 / (b * b) > 0.0)
          inverse_a2 -= depth_gap_m2 / (b * b);
      }
      const double magnitude = zero_amplitude ? linear_a : 1.0 / std::sqrt(inverse_a2);
      out.push_back(
          to_arrival(*at_nearest, std::sqrt(t2), std::copysign(magnitude, at_nearest->amplitude)));
    } else if (at_nearest != nullptr) {
      out.push_back(to_arrival(*at_nearest, at_nearest->time_s, at_nearest->amplitude));
    }
    i = j;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Arrival& a, const Arrival& b) { return a.time_s < b.time_s; });
  return out;
}

}  // namespace lblcheck
