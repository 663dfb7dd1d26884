#include "sweep/internal/reproducer.h"

#include "replies/reply_source_factory.h"

namespace lblcheck::sweep {

PingRecord recorded_ping(const Scenario& scenario, const SweepOptions& options,
                         const CellResult& cell, const std::string& note) {
  const auto source =
      make_reply_source(options.times, scenario, trigger_level_for(scenario, options));
  const PingSettings settings = ping_settings_for(scenario, options);
  const CellPing cp =
      make_cell_ping(*source, settings, Vec3(cell.x_m, cell.y_m, scenario.grid.depth_m));
  PingRecord rec;
  rec.t_s = cp.ping.t_s;
  rec.twtt_s = cp.ping.twtt_s;
  rec.depth_m = cp.ping.depth_m;
  rec.prior_pos_end_m = cp.ping.prior_pos_end_m;
  rec.true_pos_end_m = cp.truth_end_m;
  if (cp.ping.motion) rec.velocity_end_mps = cp.ping.motion->velocity_end_mps;
  std::string arrivals;
  for (const std::string& label : cp.labels) arrivals += (arrivals.empty() ? "" : ",") + label;
  rec.note = note + "; arrivals " + arrivals;
  return rec;
}

Scenario reproducer_scenario(const Scenario& scenario, const EstimatorSpec& estimator,
                             const PingRecord& ping) {
  Scenario out = scenario;
  out.pings = {ping};
  out.estimator = estimator;
  return out;
}

namespace {
std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" \t'\"$\\;&|<>()*?") == std::string::npos && !s.empty()) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string replay_command(const std::filesystem::path& file, const EstimatorSpec& estimator,
                           const SweepOptions& options) {
  std::string cmd = "lblcheck replay " + shell_quote(file.string()) + " --estimator " +
                    shell_quote(estimator.spec);
  for (const auto& [k, v] : estimator.options)
    cmd += " --estimator-opt " + shell_quote(k + "=" + v);
  if (options.tolerance.noise_sigma_s > 0.0) {
    cmd += " --noise-sigma-s " + format_double(options.tolerance.noise_sigma_s);
  }
  if (options.tolerance.floor_m != ToleranceOptions{}.floor_m) {
    cmd += " --tolerance-m " + format_double(options.tolerance.floor_m);
  }
  if (options.tolerance.k_sigma != ToleranceOptions{}.k_sigma) {
    cmd += " --tolerance-k " + format_double(options.tolerance.k_sigma);
  }
  return cmd;
}

}  // namespace lblcheck::sweep
