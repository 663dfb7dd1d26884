// builtin:paper-like — an embedded-style LBL estimator with a hidden but
// plausible defect that reproduces the seed paper's finding: no fix in the
// centre of the beacon square, even with exact reply times.
//
// THE DEFECT (a teaching example; see the loop in fix() below)
//   Gauss-Newton starts from the centroid of the replying beacons, a fair
//   guess for a vehicle working inside its array. A "stall detector" was
//   added to catch singular geometry: when the FIRST step is shorter than
//   stall_threshold_m (default 5 m) the solver is declared stalled and the
//   fix refused. But a short first step is also what a GOOD start gives:
//   whenever the vehicle is within about stall_threshold_m of the centroid
//   (the centre of the square), the start is already close to the answer.
//   Result: a disc of NO_FIX, radius ~stall_threshold_m, around the beacon
//   centroid — (50, 50) for the paper's 100 m square — for exact times
//   (with a beacon silent, around the centroid of those that replied). The
//   hole is invisible on the paper's 10 x 8 receiver grid (its nearest point
//   is 8 m from the centre); a lane through the centre, or a finer sweep,
//   shows it.
//   The lesson: judge convergence by the residual, never by the step length.
//   A user can "fix" it with `--estimator-opt stall_threshold_m=0`.
//
// Everything else is sound — input checks, at least 3 replies, collinear
// beacons refused, centred coordinates for large offsets — so that a sweep
// attributes the hole to the estimator, not to the geometry. Like the
// embedded units it imitates, it needs the depth sensor: no depth, no fix.
// Options: stall_threshold_m, max_iterations, max_range_m.
#include <array>
#include <cstdio>
#include <memory>

#include "estimators/internal/abi_adapter.h"
#include "estimators/internal/builtin_tables.h"
#include "estimators/internal/centred_problem.h"
#include "estimators/internal/gauss_newton.h"
#include "estimators/internal/linearised_start.h"
#include "estimators/internal/numeric_options.h"

namespace lblcheck::estimators {
namespace {

constexpr std::array<NumericOption, 3> kPaperLikeOptions{{
    {"stall_threshold_m", 5.0, 0.0, 1e6},
    {"max_iterations", 20.0, 1.0, 1000.0},
    {"max_range_m", 100000.0, 1.0, 1e8},
}};

constexpr double kConvergedStepM = 1e-10;

class PaperLikeEstimator {
 public:
  static std::unique_ptr<PaperLikeEstimator> create(const lblcheck_config& config,
                                                    std::string& error) {
    auto self = std::make_unique<PaperLikeEstimator>();
    std::array<double, kPaperLikeOptions.size()> values{};
    error = parse_numeric_options(config, kPaperLikeOptions, values);
    if (error.empty()) error = read_beacons(config, self->beacons_);
    if (!error.empty()) return nullptr;
    self->stall_threshold_m_ = values[0];
    self->max_iterations_ = static_cast<int>(values[1]);
    self->max_range_m_ = values[2];
    return self;
  }

  void reset() {}

  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    RangeSet ranges;
    std::string reason;
    if (read_ranges(beacons_, ping, max_range_m_, ranges, reason) != LBLCHECK_OK) {
      decline(out, LBLCHECK_INVALID_INPUT, reason);
      return;
    }
    if (!ranges.has_depth) {
      decline(out, LBLCHECK_NO_FIX, "no depth: this estimator needs the depth sensor");
      return;
    }
    if (ranges.count < 3) {
      decline(out, LBLCHECK_NO_FIX, "fewer than 3 replies");
      return;
    }
    const CentredProblem problem = centre(ranges);
    if (linearised_start_2d(problem).kind == StartKind::kCollinear) {
      decline(out, LBLCHECK_NO_FIX, "replying beacons are collinear");
      return;
    }
    Vec3 q = Vec3(0.0, 0.0, problem.z_local_m);  // the centroid of the beacons, at depth
    for (int it = 0; it < max_iterations_; ++it) {
      const Vec3 step = gauss_newton_step(problem, q);
      const double step_m = step.norm();
      // THE DEFECT: meant to catch a singular Jacobian, this also fires when
      // the centroid start is simply close to the answer.
      if (it == 0 && step_m < stall_threshold_m_) {
        char text[LBLCHECK_REASON_LEN];
        std::snprintf(text, sizeof(text), "solver stalled (first step %.3g m < %.3g m)", step_m,
                      stall_threshold_m_);
        decline(out, LBLCHECK_NO_FIX, text);
        return;
      }
      q += step;
      if (step_m < kConvergedStepM) break;
    }
    if (!q.allFinite() || range_rms_m(problem, q) > kAcceptRmsM) {
      decline(out, LBLCHECK_NO_FIX, "no convergence");
      return;
    }
    accept(out, problem.to_end(q));
  }

 private:
  // Ranges that do not meet within this RMS are refused rather than fixed.
  static constexpr double kAcceptRmsM = 5.0;
  BeaconArray beacons_;
  double stall_threshold_m_ = 5.0;
  int max_iterations_ = 20;
  double max_range_m_ = 100000.0;
};

constexpr lblcheck_estimator_api kPaperLikeTable =
    // Declares only what is true: no state between pings. It needs the depth,
    // never reads the prior, gives no covariance and raises no flags.
    AbiAdapter<PaperLikeEstimator>::table("paper-like", "1.0.0", LBLCHECK_CAP_STATELESS,
                                          LBLCHECK_MAX_BEACONS);

}  // namespace

const lblcheck_estimator_api* paper_like_estimator_api() {
  return &kPaperLikeTable;
}

}  // namespace lblcheck::estimators
