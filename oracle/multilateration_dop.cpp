// Dilution of precision, analytic covariance and Cramer-Rao bound from the
// unit line-of-sight Jacobian H (d range / d position). Analytic because it
// is exact for Gaussian range noise and costs well under a microsecond.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "oracle/internal/multilateration_detail.h"
#include "oracle/internal/range_residual.h"

namespace lblcheck::mlat {
namespace {

Vec3 offset_to(const CentredProblem& problem, const Vec3& pos_c_m, size_t i) {
  Vec3 d = pos_c_m - problem.beacons_c_m[i];
  if (problem.dims == 2) d.z() = problem.depth_c_m - problem.beacons_c_m[i].z();
  return d;
}

template <int D>
Dop dop(const CentredProblem& problem, const Vec3& pos_c_m) {
  using MatD = Eigen::Matrix<double, D, D>;
  MatD hth = MatD::Zero();
  for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
    const Vec3 d = offset_to(problem, pos_c_m, i);
    const double dist_m = d.norm();
    if (!(dist_m > 0.0)) continue;  // at a beacon: no direction, no information
    const Eigen::Matrix<double, D, 1> h = d.head<D>() / dist_m;
    hth += h * h.transpose();
  }
  Eigen::SelfAdjointEigenSolver<MatD> eig;
  eig.computeDirect(hth);
  const auto& lambda = eig.eigenvalues();  // ascending
  // Below this reciprocal condition number the inverse is rounding noise.
  constexpr double kMinRcond = 1e-12;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Dop out;
  MatD g = MatD::Zero();
  Eigen::Matrix<bool, D, 1> unobservable = Eigen::Matrix<bool, D, 1>::Constant(false);
  for (int k = 0; k < D; ++k) {
    const auto v = eig.eigenvectors().col(k);
    if (lambda[D - 1] > 0.0 && lambda[k] > kMinRcond * lambda[D - 1]) {
      g += v * v.transpose() / lambda[k];
      continue;
    }
    out.singular = true;
    for (int j = 0; j < D; ++j)
      if (std::abs(v[j]) > 1e-6) unobservable[j] = true;
  }
  for (int j = 0; j < D; ++j) {
    if (!unobservable[j]) continue;
    g.row(j).setZero();
    g.col(j).setZero();
    g(j, j) = kInf;
  }
  out.g.topLeftCorner<D, D>() = g;
  out.hdop = std::sqrt(g(0, 0) + g(1, 1));
  out.vdop = D == 3 ? std::sqrt(out.g(2, 2)) : 0.0;
  out.gdop = std::sqrt(g.trace());
  return out;
}

}  // namespace

std::vector<double> range_residuals_m(const CentredProblem& problem, const Vec3& pos_c_m) {
  std::vector<double> out(problem.beacons_c_m.size());
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = offset_to(problem, pos_c_m, i).norm() - problem.ranges_m[i];
  return out;
}

double sum_sq_residuals_m2(const CentredProblem& problem, const Vec3& pos_c_m) {
  double sum_m2 = 0.0;
  for (size_t i = 0; i < problem.beacons_c_m.size(); ++i) {
    const double r = offset_to(problem, pos_c_m, i).norm() - problem.ranges_m[i];
    sum_m2 += r * r;
  }
  return sum_m2;
}

Dop dilution_of_precision(const CentredProblem& problem, const Vec3& pos_c_m) {
  return problem.dims == 2 ? dop<2>(problem, pos_c_m) : dop<3>(problem, pos_c_m);
}

std::optional<Eigen::Matrix3d> jacobian_covariance_m2(const CentredProblem& problem,
                                                      const Vec3& pos_c_m) {
  // The decomposition and truncation rule of ceres::Covariance (DENSE_SVD,
  // its default min_reciprocal_condition_number 1e-14 and null_space_rank
  // 0), so the numbers are its numbers to rounding. Not its very matrix type:
  // BDCSVD of that type is also instantiated inside the Ceres library, built
  // with other flags, and the two copies of one template must not meet at
  // link time (under AddressSanitizer one frees what the other allocated).
  using Matrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor | Eigen::DontAlign>;
  constexpr double kMinReciprocalCondition = 1e-14;
  const int d = problem.dims;
  const int n = static_cast<int>(problem.beacons_c_m.size());
  Matrix jacobian = Matrix::Zero(n, d);
  for (int i = 0; i < n; ++i) {
    // The cost functions' own Jacobian (the solvers' residuals, to the bit).
    double residual = 0.0;
    if (d == 2) {
      const RangeResidual<2> term{problem.beacons_c_m[i], problem.ranges_m[i], problem.depth_c_m};
      term.evaluate(pos_c_m.data(), &residual, jacobian.row(i).data());
    } else {
      const RangeResidual<3> term{problem.beacons_c_m[i], problem.ranges_m[i], problem.depth_c_m};
      term.evaluate(pos_c_m.data(), &residual, jacobian.row(i).data());
    }
  }
  const Eigen::BDCSVD<Matrix> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd singular = svd.singularValues();
  if (singular.size() < d || !(singular[0] > 0.0)) return std::nullopt;
  Eigen::VectorXd inverse_sq = Eigen::VectorXd::Zero(singular.size());
  for (int k = 0; k < singular.size(); ++k) {
    if (singular[k] / singular[0] < std::sqrt(kMinReciprocalCondition)) return std::nullopt;
    inverse_sq[k] = 1.0 / (singular[k] * singular[k]);
  }
  const Matrix covariance = svd.matrixV() * inverse_sq.asDiagonal() * svd.matrixV().transpose();
  const double sigma2 = problem.range_sigma_m * problem.range_sigma_m;
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) out(r, c) = covariance(r, c) * sigma2;
  if (!out.allFinite()) return std::nullopt;
  return out;
}

}  // namespace lblcheck::mlat
