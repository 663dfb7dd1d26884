// Fixtures for the multilateration oracle tests: the paper's beacon square,
// pings made from a true position (exact or with one-way timing noise), and
// comparisons that treat an AMBIGUOUS fix as the pair of solutions it is.
#pragma once

#include <rapidcheck.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/ping.h"
#include "core/straight_line_times.h"
#include "oracle/multilateration.h"

namespace lblcheck::mlat_test {

constexpr double kSoundSpeedMps = 1535.0;

// "B<i>". (Built by append: GCC 12 warns falsely on "B" + std::to_string(i).)
inline std::string beacon_id(int i) {
  std::string id = "B";
  id += std::to_string(i);
  return id;
}

// Beacons at the corners of the paper's 100 m square, 10 m deep, numbered
// counter-clockwise from the lower left.
inline LblConfig paper_square(double turnaround_s = 0.0) {
  LblConfig config;
  config.beacons = {
      {"B1", {0, 0, 10}}, {"B2", {100, 0, 10}}, {"B3", {100, 100, 10}}, {"B4", {0, 100, 10}}};
  config.sound_speed_mps = kSoundSpeedMps;
  config.turnaround_s = turnaround_s;
  return config;
}

// Beacons at different depths (not coplanar): a unique 3-D fix without depth.
inline LblConfig tilted_array() {
  LblConfig config = paper_square();
  config.beacons[0].pos_end_m.z() = 2.0;
  config.beacons[1].pos_end_m.z() = 18.0;
  config.beacons[2].pos_end_m.z() = 4.0;
  config.beacons[3].pos_end_m.z() = 15.0;
  return config;
}

// Round-trip times from `truth`, with one-way timing noise of sigma_s drawn from `rng`.
inline std::vector<double> twtt_from(const LblConfig& config, const Vec3& truth,
                                     double sigma_s = 0.0, std::mt19937_64* rng = nullptr) {
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> out = straight_line_one_way_s(config, truth);
  for (double& t_s : out) {
    if (rng != nullptr) t_s += sigma_s * noise(*rng);
    t_s = round_trip_s(t_s, config.turnaround_s);
  }
  return out;
}

inline Ping ping_from(const LblConfig& config, const Vec3& truth, bool with_depth,
                      double sigma_s = 0.0, std::mt19937_64* rng = nullptr) {
  Ping ping;
  ping.twtt_s = twtt_from(config, truth, sigma_s, rng);
  if (with_depth) ping.depth_m = truth.z();
  return ping;
}

// Distance from `truth` to the nearer of the fix and its mirror.
inline double nearest_solution_error_m(const OracleFix& fix, const Vec3& truth) {
  double err = (fix.pos_end_m - truth).norm();
  if (fix.mirror_pos_end_m) err = std::min(err, (*fix.mirror_pos_end_m - truth).norm());
  return err;
}

// Whether {a, b} and {c, d} are the same pair of points within tol_m.
inline bool same_pair(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double tol_m) {
  const bool straight = (a - c).norm() <= tol_m && (b - d).norm() <= tol_m;
  const bool crossed = (a - d).norm() <= tol_m && (b - c).norm() <= tol_m;
  return straight || crossed;
}

// Covariances equal within rel_tol of the larger norm of their finite
// entries, with infinite (unobservable) entries in the same places.
inline bool same_covariance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double rel_tol) {
  double scale = 0.0;
  for (int i = 0; i < 9; ++i)
    if (std::isfinite(a(i))) scale = std::max(scale, std::abs(a(i)));
  for (int i = 0; i < 9; ++i) {
    if (std::isinf(a(i)) || std::isinf(b(i))) {
      if (a(i) != b(i)) return false;
    } else if (!(std::abs(a(i) - b(i)) <= rel_tol * scale)) {
      return false;
    }
  }
  return true;
}

// Applies x -> R x + t to every beacon.
inline LblConfig transformed(const LblConfig& config, const Eigen::Matrix3d& rotation,
                             const Vec3& translation_m) {
  LblConfig out = config;
  for (Beacon& b : out.beacons) b.pos_end_m = rotation * b.pos_end_m + translation_m;
  return out;
}

// A double uniform in [lo, hi] on a 2^20 grid (RapidCheck has no ranged double).
inline rc::Gen<double> gen_uniform(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, (1 << 20) + 1),
                      [lo, hi](int k) { return lo + (hi - lo) * k / double(1 << 20); });
}

// Upper/lower quantile of chi-square with k degrees of freedom for standard
// normal quantile z (Wilson-Hilferty; accurate to < 0.1 % for k in the thousands).
inline double chi2_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

}  // namespace lblcheck::mlat_test
