// `lblcheck fix`: one ping through the multilateration oracle,
// printed as JSON: the fix, its mirror when AMBIGUOUS, the geometry class,
// DOPs, Cramer-Rao bound, covariance and residuals. Bad input (wrong number
// of times, negative times, non-finite depth) is an InputError: exit 2.
// A fix that fails for data reasons (too few replies) is still printed, exit 0.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command_registry.h"
#include "cli/scenario_option.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "core/parse_values.h"
#include "oracle/multilateration.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct FixArgs {
  std::string scenario;
  std::string twtt;
  std::string depth;  // empty = no depth reading: 3-D solve
  std::string prior;  // empty = none; X,Y,Z picks between mirror solutions
  std::string sigma_s;
  std::string loss = "none";
  std::string loss_scale_m;
  std::string hdop_threshold;
  std::string covariance = "ceres";
};

// JSON has no NaN or infinity: those (unobservable, singular) become null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json point(const Vec3& p) {
  return {{"x_m", number(p.x())}, {"y_m", number(p.y())}, {"z_m", number(p.z())}};
}

std::vector<double> parse_twtt(const FixArgs& args, const LblConfig& config) {
  std::vector<double> twtt = parse_double_list(args.twtt, "--twtt-s", /*allow_nan=*/true);
  if (twtt.size() != config.beacons.size()) {
    std::ostringstream why;
    why << "expected " << config.beacons.size() << " round-trip times (one per beacon of scenario '"
        << args.scenario << "', nan for no reply), got " << twtt.size();
    throw InputError("--twtt-s", why.str());
  }
  for (size_t i = 0; i < twtt.size(); ++i) {
    if (!std::isnan(twtt[i]) && twtt[i] < turnaround_of(config, i)) {
      std::ostringstream why;
      why << "time " << i + 1 << " (" << twtt[i] << " s) is "
          << (twtt[i] < 0.0 ? "negative" : "shorter than the turnaround delay") << "";
      throw InputError("--twtt-s", why.str());
    }
  }
  return twtt;
}

OracleOptions parse_options(const FixArgs& args) {
  OracleOptions options;
  if (!args.sigma_s.empty())
    options.timing_sigma_s = parse_finite_double(args.sigma_s, "--sigma-s");
  if (!args.loss_scale_m.empty())
    options.loss_scale_m = parse_finite_double(args.loss_scale_m, "--loss-scale-m");
  if (!args.hdop_threshold.empty())
    options.hdop_threshold = parse_finite_double(args.hdop_threshold, "--hdop-threshold");
  options.loss = args.loss == "huber"    ? RobustLoss::kHuber
                 : args.loss == "cauchy" ? RobustLoss::kCauchy
                                         : RobustLoss::kNone;
  options.covariance =
      args.covariance == "analytic" ? CovarianceSource::kAnalytic : CovarianceSource::kCeres;
  if (const std::string why = options.validate(); !why.empty()) throw InputError("fix", why);
  return options;
}

nlohmann::json to_json(const OracleFix& fix, const LblConfig& config,
                       const OracleOptions& options) {
  // A position that is not a fix (too few replies, no convergence) is null,
  // so that no consumer mistakes the origin for an answer.
  nlohmann::json out = fix.usable
                           ? point(fix.pos_end_m)
                           : nlohmann::json{{"x_m", nullptr}, {"y_m", nullptr}, {"z_m", nullptr}};
  out["class"] = to_string(fix.geometry);
  out["hdop"] = number(fix.hdop);
  out["vdop"] = number(fix.vdop);
  out["gdop"] = number(fix.gdop);
  out["crb_horizontal_m"] = number(fix.crb_horizontal_m);
  out["crb_position_m"] = number(fix.crb_position_m);
  out["termination"] = to_string(fix.termination);
  out["message"] = fix.message;
  out["usable"] = fix.usable;
  out["mirror"] = fix.mirror_pos_end_m ? point(*fix.mirror_pos_end_m) : nlohmann::json();
  nlohmann::json residuals = nlohmann::json::array(), used = nlohmann::json::array();
  for (size_t i = 0; i < fix.residuals_m.size(); ++i) {
    residuals.push_back(number(fix.residuals_m[i]));
    used.push_back(config.beacons[fix.beacons_used[i]].id);
  }
  out["residuals_m"] = residuals;
  out["beacons_used"] = used;
  nlohmann::json cov = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 3; ++c) row.push_back(number(fix.covariance_m2(r, c)));
    cov.push_back(row);
  }
  out["covariance_m2"] = cov;
  out["covariance_source"] = to_string(options.covariance);
  out["range_sigma_m"] = number(fix.range_sigma_m);
  out["timing_sigma_s"] = options.timing_sigma_s;
  out["chi2"] = number(fix.chi2);
  out["dof"] = fix.dof;
  out["replies_used"] = fix.replies_used;
  out["solved_dims"] = fix.solved_dims;
  out["iterations"] = fix.iterations;
  out["loss"] = to_string(options.loss);
  out["sound_speed_mps"] = config.sound_speed_mps;
  out["turnaround_s"] = config.turnaround_s;
  if (!turnarounds_agree(config)) out["beacon_turnaround_s"] = beacon_turnarounds_s(config);
  return out;
}

void run_fix(const FixArgs& args) {
  const Scenario scenario = load_scenario(args.scenario);
  const LblConfig config = make_lbl_config(scenario);
  const OracleOptions options = parse_options(args);
  Ping ping;
  ping.twtt_s = parse_twtt(args, config);
  if (!args.depth.empty()) ping.depth_m = parse_finite_double(args.depth, "--depth-m");
  if (!args.prior.empty()) ping.prior_pos_end_m = parse_vec3(args.prior, "--prior-m");
  const OracleFix fix = solve_fix(config, ping, options);
  // Everything the command checks is checked above; what remains is the
  // scenario itself (e.g. a beacon the oracle cannot use).
  if (fix.termination == OracleTermination::kInvalidInput)
    throw InputError(args.scenario, fix.message);
  std::cout << to_json(fix, config, options).dump(2) << "\n";
  set_exit_code(kExitOk);
}

void setup_fix_command(CLI::App& app) {
  auto args = std::make_shared<FixArgs>();
  auto* command = app.add_subcommand(
      "fix",
      "Solve one ping with the multilateration oracle and print the fix and geometry diagnostics "
      "as JSON (x_m, y_m, z_m, class, hdop, gdop, crb, covariance, residuals, mirror). Class "
      "AMBIGUOUS reports both mirror solutions; a failed fix is still printed (exit 0)");
  add_scenario_option(*command, args->scenario, ScenarioDefault::kPaper);
  command
      ->add_option("--twtt-s,--twtt", args->twtt,
                   "Round-trip reply times in seconds, one per beacon in scenario order, "
                   "comma-separated; 'nan' = no reply")
      ->required();
  command->add_option(
      "--depth-m,--depth", args->depth,
      "Vehicle depth from a depth sensor (m, positive down): solve 2-D at it. "
      "Without it the solve is 3-D (mirror-ambiguous when the beacons are coplanar)");
  command->add_option(
      "--prior-m,--prior", args->prior,
      "X,Y,Z prior position (m, END frame): picks the primary of two mirror solutions");
  command->add_option("--sigma-s", args->sigma_s,
                      "One-way timing noise sigma in seconds for covariance and CRB (range sigma = "
                      "c * sigma; default 1e-5)");
  command->add_option("--loss", args->loss, "Robust loss for outlier replies")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
      ->capture_default_str();
  command->add_option("--loss-scale-m", args->loss_scale_m,
                      "Residual (m) where the robust loss starts to bend (default 1)");
  command->add_option("--hdop-threshold", args->hdop_threshold,
                      "HDOP above which the fix is ILL_CONDITIONED (default 10)");
  command
      ->add_option("--covariance", args->covariance,
                   "Covariance from ceres::Covariance or analytic")
      ->check(CLI::IsMember({"ceres", "analytic"}))
      ->capture_default_str();
  command->callback([args] { run_fix(*args); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("fix",
                          "solve one ping with the oracle: the fix and its geometry, as JSON",
                          setup_fix_command);

}  // namespace lblcheck::cli
