#include "reports/provenance.h"

#include "core/build_version.h"
#include "core/invocation.h"
#include "reports/json_io.h"

namespace lblcheck::reports {

Provenance this_run_provenance(std::string scenario_fingerprint, std::string estimator_name,
                               std::string estimator_version) {
  const Invocation& run = invocation();
  return {build_version(),           run.command_line,
          run.started_utc,           std::move(scenario_fingerprint),
          std::move(estimator_name), std::move(estimator_version)};
}

namespace {
std::vector<std::pair<std::string, std::string>> fields(const Provenance& p) {
  return {{"lblcheck_version", p.lblcheck_version},
          {"command_line", p.command_line},
          {"date_utc", p.date_utc},
          {"scenario_fingerprint", p.scenario_fingerprint},
          {"estimator_name", p.estimator_name},
          {"estimator_version", p.estimator_version}};
}
}  // namespace

nlohmann::json provenance_json(const Provenance& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : fields(p)) {
    j[key] = value;
  }
  return j;
}

void add_provenance_properties(std::vector<JunitSuite>& suites, const Provenance& p) {
  const auto props = fields(p);
  for (JunitSuite& s : suites) {
    s.properties.insert(s.properties.begin(), props.begin(), props.end());
  }
}

std::filesystem::path csv_sidecar_path(const std::filesystem::path& csv_path) {
  std::filesystem::path out = csv_path;
  out += ".json";
  return out;
}

void write_csv_sidecar(const std::filesystem::path& csv_path, const Provenance& p,
                       const nlohmann::json& metadata) {
  nlohmann::json j = {{kProvenanceKey, provenance_json(p)}, {"file", csv_path.filename().string()}};
  for (const auto& [key, value] : metadata.items()) {
    j[key] = value;
  }
  write_json(csv_sidecar_path(csv_path), j);
}

}  // namespace lblcheck::reports
