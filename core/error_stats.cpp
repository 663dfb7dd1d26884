#include "core/error_stats.h"
#include "core/nan.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace lblcheck {
namespace {

double percentile(const std::vector<double>& sorted, double fraction) {
  const double h = fraction * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// The radius holding `fraction` of the distribution, by bisection on the
// (monotone) circular probability.
double radius_holding(double sigma_major_m, double sigma_minor_m, double fraction) {
  if (!(sigma_major_m > 0.0)) {
    return 0.0;
  }
  double lo = 0.0, hi = 10.0 * sigma_major_m;  // holds 1 - 2e-23: beyond any fraction asked
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (circular_probability(sigma_major_m, sigma_minor_m, mid) < fraction ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double circular_probability(double sigma_major_m, double sigma_minor_m, double radius_m) {
  if (!(radius_m > 0.0)) {
    return 0.0;
  }
  if (!(sigma_major_m > 0.0)) {
    return 1.0;
  }
  if (!(sigma_minor_m > 1e-9 * sigma_major_m)) {  // all along one line: a 1-D normal
    return std::erf(radius_m / (sigma_major_m * std::numbers::sqrt2));
  }
  // In polar coordinates the radial integral is closed-form:
  // P = 1 / (2 pi s1 s2) * integral over theta of (1 - exp(-R^2 q / 2)) / q,
  // q = cos^2 / s1^2 + sin^2 / s2^2. The integrand is smooth and periodic, so
  // the trapezoid rule converges geometrically.
  constexpr int kSteps = 2048;
  const double a = 1.0 / (sigma_major_m * sigma_major_m);
  const double b = 1.0 / (sigma_minor_m * sigma_minor_m);
  double sum = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const double theta = 2.0 * std::numbers::pi * (k + 0.5) / kSteps;
    const double c = std::cos(theta), s = std::sin(theta);
    const double q = a * c * c + b * s * s;
    sum += -std::expm1(-0.5 * radius_m * radius_m * q) / q;
  }
  const double integral = sum * 2.0 * std::numbers::pi / kSteps;
  return std::min(1.0, integral / (2.0 * std::numbers::pi * sigma_major_m * sigma_minor_m));
}

HorizontalErrorStats horizontal_error_stats(std::span<const Eigen::Vector2d> errors_m) {
  HorizontalErrorStats out;
  std::vector<double> lengths;
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& e : errors_m) {
    if (!e.allFinite()) {
      continue;
    }
    lengths.push_back(e.norm());
    moment += e * e.transpose();
  }
  out.count = static_cast<int>(lengths.size());
  if (lengths.empty()) {
    out.median_m = out.p95_m = out.cep50_m = out.cep95_m = out.drms2_m = kNaN;
    return out;
  }
  std::sort(lengths.begin(), lengths.end());
  out.median_m = percentile(lengths, 0.5);
  out.p95_m = percentile(lengths, 0.95);
  moment /= static_cast<double>(lengths.size());
  out.drms2_m = 2.0 * std::sqrt(moment.trace());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> principal(moment);
  const double major_m = std::sqrt(std::max(0.0, principal.eigenvalues()(1)));
  const double minor_m = std::sqrt(std::max(0.0, principal.eigenvalues()(0)));
  out.cep50_m = radius_holding(major_m, minor_m, 0.5);
  out.cep95_m = radius_holding(major_m, minor_m, 0.95);
  return out;
}

}  // namespace lblcheck
