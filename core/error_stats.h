// Statistics of horizontal position errors (fix minus truth, metres), as
// every report gives them: the median and 95th percentile of the error's
// length, CEP50 and CEP95, and 2DRMS.
#pragma once

#include <Eigen/Core>
#include <span>

namespace lblcheck {

struct HorizontalErrorStats {
  int count = 0;          // errors summarised; the rest are NaN without any
  double median_m = 0.0;  // median of |error| (linear interpolation between order statistics)
  double p95_m = 0.0;     // 95th percentile of |error|, likewise
  // Radius about the truth holding 50 % / 95 % of a zero-mean bivariate
  // normal with the errors' second moments (mean of e e^T): the Gaussian
  // model of the errors. Equal to median_m / p95_m for unbiased Gaussian
  // errors; outliers fatten the tail past them.
  double cep50_m = 0.0;
  double cep95_m = 0.0;
  double drms2_m = 0.0;  // twice the RMS of |error|
};

// NaN everywhere and count 0 when `errors_m` is empty; non-finite errors
// are left out.
HorizontalErrorStats horizontal_error_stats(std::span<const Eigen::Vector2d> errors_m);

// The probability that a zero-mean bivariate normal with principal standard
// deviations sigma_major_m >= sigma_minor_m >= 0 lies within `radius_m`.
double circular_probability(double sigma_major_m, double sigma_minor_m, double radius_m);

}  // namespace lblcheck
