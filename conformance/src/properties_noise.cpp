// The noise property: one case, many noisy pings. Judges the error against
// the Cramer-Rao bound (or the least-squares optimum where the geometry is
// nonlinear at the noise scale) and, where the estimator reports one, the
// covariance: never below the bound, and consistent with the errors (NEES).
#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "conformance/src/property_checks.h"
#include "conformance/src/property_support.h"

namespace lblcheck::conformance::detail {
namespace {

// How many one-way sigmas of travel time every reply must be clear of its
// turnaround for the noise property: a 6-sigma draw is about 1 in 10^9.
constexpr double kNoiseClearSigmas = 6.0;

// Smallest lambda with P v = lambda CRB v: below 1 the covariance claims
// more certainty than any unbiased estimator can have in direction v.
double covariance_to_bound_ratio(const Eigen::Matrix2d& p, const Eigen::Matrix2d& crb) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(p, crb,
                                                                         Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return 0.0;
  return solver.eigenvalues().minCoeff();
}

}  // namespace

PropertyResult check_noise(EstimatorClient& client, const Genome& g,
                           const PropertyTolerances& tol) {
  // The CRB is a linearised bound: valid inside the layout, not metres from a
  // beacon or on a baseline where the range geometry is strongly nonlinear.
  const int where = static_cast<int>(g[kVehicleKind]);
  if (where != 0 && where != 4) return discard();
  const Case c = build_case(g);
  const Ping exact = exact_ping(c);
  OracleOptions oo;
  oo.timing_sigma_s = g[kNoiseSigmaS];
  // Within a few sigma of a beacon the noise would make replies arrive before
  // they were sent, and the CRB does not hold there either.
  for (size_t b = 0; b < exact.twtt_s.size(); ++b) {
    const double one_way_s = (exact.twtt_s[b] - turnaround_of(c.config, b)) / 2.0;
    if (one_way_s < kNoiseClearSigmas * oo.timing_sigma_s) {
      return discard();
    }
  }
  const OracleFix o = solve_fix(c.config, exact, oo);
  if (!o.usable || o.geometry != GeometryClass::kWellPosed) return discard();
  const double crb2 = o.crb_horizontal_m * o.crb_horizontal_m;
  const Eigen::Matrix2d crb_m2 = o.covariance_m2.topLeftCorner<2, 2>();
  // The estimator is told the noise it gets, as a real one is configured
  // with its sensor's timing accuracy: its covariance can then be judged.
  LblConfig config = c.config;
  config.timing_sigma_s = oo.timing_sigma_s;
  client.configure(config);
  NormalStream normal(static_cast<uint64_t>(g[kNoiseSeed]) * 7919 + 1);
  const double tol_m = fix_tolerance_m(c, tol);
  double sum_err2 = 0.0, sum_nees = 0.0;
  int fixes = 0, declined = 0, with_covariance = 0;
  std::vector<Ping> noisy;
  noisy.reserve(static_cast<size_t>(tol.noise_pings));
  Ping worst_ping = exact, worst_nees_ping = exact, first_declined_ping = exact;
  FixOutcome worst, worst_nees_fix, first_declined;
  double worst_err = -1.0, worst_nees = -1.0;
  for (int i = 0; i < tol.noise_pings; ++i) {
    Ping p = exact;
    // One-way sigma: a round trip carries 2 sigma.
    for (double& t : p.twtt_s) t += 2.0 * oo.timing_sigma_s * normal.next();
    const FixOutcome f = client.fix(p);
    if (f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput) {
      if (declined++ == 0) first_declined = f, first_declined_ping = p;
      continue;
    }
    if (!usable_fix(f)) {
      return fail(config, p, c.truth_end_m, f, to_string(f.kind), "noisy replies");
    }
    if (auto bad = check_fix_contract(client, config, p, c.truth_end_m, f)) return *bad;
    if (std::fabs(f.pos_end_m->z() - *p.depth_m) > tol_m) {
      return fail(config, p, c.truth_end_m, f, "WRONG_DEPTH",
                  "noisy replies: z of the fix is not the depth reading");
    }
    const Eigen::Vector2d e = (*f.pos_end_m - c.truth_end_m).head<2>();
    sum_err2 += e.squaredNorm();
    ++fixes;
    if (e.norm() > worst_err) worst_err = e.norm(), worst_ping = p, worst = f;
    noisy.push_back(p);  // fixed: judged against the benchmark on the same replies
    if (!f.covariance_m2) continue;
    const Eigen::Matrix2d cov_m2 = f.covariance_m2->topLeftCorner<2, 2>();
    double ratio = covariance_to_bound_ratio(cov_m2, crb_m2);
    if (ratio < 1.0 / tol.covariance_factor) {
      // The bound at the truth; an estimator knows only its fix, where weak
      // geometry can give a tighter linearised covariance. Held then to the
      // benchmark's own covariance on these very replies.
      const OracleFix same = solve_fix(config, p, oo);
      if (same.usable) {
        ratio = std::max(
            ratio, covariance_to_bound_ratio(cov_m2, same.covariance_m2.topLeftCorner<2, 2>()));
      }
    }
    if (ratio < 1.0 / tol.covariance_factor) {
      return fail(config, p, c.truth_end_m, f, "OVERCONFIDENT",
                  "noisy replies (one-way sigma " + std::to_string(oo.timing_sigma_s) +
                      " s, stated in the configuration): the covariance is " +
                      std::to_string(ratio) +
                      " x the Cramer-Rao bound in its most confident direction; no unbiased "
                      "estimator can be below 1");
    }
    // A fix flagged AMBIGUOUS says another root fits as well: its covariance
    // describes the root it took, not the jump to the other, so it stays out
    // of the NEES (the bound above still holds for it).
    if ((f.flags & kFlagAmbiguous) != 0) continue;
    const double nees = e.dot(cov_m2.ldlt().solve(e));
    sum_nees += nees;
    ++with_covariance;
    if (nees > worst_nees) worst_nees = nees, worst_nees_ping = p, worst_nees_fix = f;
  }
  if (declined > tol.noise_pings / 10) {
    return fail(config, first_declined_ping, c.truth_end_m, first_declined,
                to_string(first_declined.kind),
                "noisy replies: " + std::to_string(declined) + " of " +
                    std::to_string(tol.noise_pings) + " pings declined in WELL_POSED geometry");
  }
  // Mean NEES over the fixes with a covariance: its expectation is 2 (the
  // horizontal dimensions); far above, the covariance understates the error.
  // Judged only where the errors are in the linear regime the covariance
  // describes (within the noise ratio of the CRB): where the range geometry
  // is nonlinear at the noise scale, no Gaussian covariance fits them.
  const double floor2 = tol.fix_floor_m * tol.fix_floor_m;
  const double mse = sum_err2 / std::max(fixes, 1);
  const bool linear_regime = mse / (crb2 + floor2) <= tol.noise_ratio_max;
  if (linear_regime && with_covariance >= tol.noise_pings / 2) {
    const double mean_nees = sum_nees / with_covariance;
    if (mean_nees > tol.covariance_factor * 2.0) {
      return fail(config, worst_nees_ping, c.truth_end_m, worst_nees_fix, "OVERCONFIDENT",
                  "noisy replies: mean NEES " + std::to_string(mean_nees) + " over " +
                      std::to_string(with_covariance) +
                      " fixes (2 expected): the covariance understates the error");
    }
  }
  if (linear_regime) return pass();
  // Over the CRB, which is only the linearised limit: where the range
  // geometry is nonlinear at the noise scale (near-degenerate layouts), even
  // the least-squares optimum on the same noisy replies errs beyond it. The
  // bound is then the benchmark's own mean squared error.
  double oracle_err2 = 0.0;
  for (const Ping& p : noisy) {
    const OracleFix on_noise = solve_fix(c.config, p, oo);
    oracle_err2 +=
        on_noise.usable ? (on_noise.pos_end_m - c.truth_end_m).head<2>().squaredNorm() : crb2;
  }
  const double oracle_mse = oracle_err2 / static_cast<double>(noisy.size());
  const double ratio = mse / (std::max(crb2, oracle_mse) + floor2);
  if (ratio <= tol.noise_ratio_max) return pass();
  return fail(config, worst_ping, c.truth_end_m, worst, "WRONG_FIX",
              "noisy replies: mean squared error " + std::to_string(ratio) +
                  " x the oracle's bound (CRB " + std::to_string(o.crb_horizontal_m) +
                  " m, least-squares RMS " + std::to_string(std::sqrt(oracle_mse)) + " m)");
}

}  // namespace lblcheck::conformance::detail
