#include "sim/mission_files.h"

#include "core/atomic_file.h"
#include "core/errors.h"
#include "reports/json_io.h"
#include "reports/provenance.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario_fingerprint.h"
#include "sim/internal/wire_autopilot.h"
#include "sim/mission_report.h"

namespace lblcheck::sim {
MissionResult fly_mission_to_dir(const Scenario& scenario, const MissionOptions& options,
                                 const std::string& estimator_spec,
                                 const EstimatorOptions& estimator_options,
                                 const std::filesystem::path& dir, const MissionControl& control) {
  if (const std::string why = options.validate(); !why.empty()) {
    throw InputError("mission", why);
  }
  std::unique_ptr<EstimatorClient> client = open_estimator(estimator_spec, estimator_options);
  client->configure(make_lbl_config(scenario));
  return fly_mission_with_client(scenario, options, *client, estimator_spec, dir, control);
}

MissionResult fly_mission_with_client(const Scenario& scenario, const MissionOptions& options,
                                      EstimatorClient& client, const std::string& estimator_label,
                                      const std::filesystem::path& dir,
                                      const MissionControl& control) {
  if (const std::string why = options.validate(); !why.empty()) {
    throw InputError("mission", why);
  }
  std::unique_ptr<Autopilot> vehicle_helm;  // lives through the flight
  if (options.helm == Helm::kVehicle && control.autopilot == nullptr) {
    if (!scenario.mission) {
      throw InputError(scenario.source, "mission", "the scenario has no mission");
    }
    vehicle_helm = make_vehicle_autopilot(client, *scenario.mission);
  }
  ensure_directory(dir);
  const EstimatorIdentity who = client.identity();
  const reports::Provenance provenance =
      reports::this_run_provenance(scenario_fingerprint(scenario), who.name, who.version);
  // The sidecar before the first row, so a reader of a mission in flight
  // (hil-serve) knows what it is reading.
  reports::write_csv_sidecar(dir / "pings.csv", provenance,
                             {{"what", "lblcheck mission: one row per ping"},
                              {"scenario", scenario.name},
                              {"estimator", estimator_label},
                              {"times", options.times},
                              {"loop", options.loop == LoopMode::kClosed ? "closed" : "open"}});
  PingCsvStream csv(dir / "pings.csv", scenario.beacons.size());
  MissionControl inner = control;
  if (vehicle_helm) {
    inner.autopilot = vehicle_helm.get();
  }
  inner.on_ping = [&](const PingRow& row) {
    csv.write(row);
    if (control.on_ping) {
      control.on_ping(row);
    }
  };
  MissionResult result = run_mission(scenario, options, client, inner);
  nlohmann::json summary = mission_summary_json(scenario, options, estimator_label, result);
  summary[reports::kProvenanceKey] = reports::provenance_json(provenance);
  reports::write_json(dir / "summary.json", summary);
  const std::string title = trajectory_title(options, estimator_label);
  write_trajectory_png(scenario, result, title, dir / "trajectory.png");
  write_error_pngs(result, title, dir);
  return result;
}

}  // namespace lblcheck::sim
