#include "scale/run_manifest.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace lblcheck::scale {

namespace {

constexpr const char* kFormat = "lblcheck sharded sweep v1";

template <typename T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json options_json(const sweep::SweepOptions& o) {
  nlohmann::json prior = nullptr;
  if (o.prior_offset_m)
    prior = {o.prior_offset_m->x(), o.prior_offset_m->y(), o.prior_offset_m->z()};
  return {{"times", o.times},
          {"trigger_level", optional_json(o.trigger_level)},
          {"spacing_m", o.spacing_m},
          {"area", optional_json(o.area)},
          {"give_depth", o.give_depth},
          {"refine_levels", o.refine_levels},
          {"tolerance_floor_m", o.tolerance.floor_m},
          {"tolerance_k_sigma", o.tolerance.k_sigma},
          {"noise_sigma_s", o.tolerance.noise_sigma_s},
          {"seed", o.seed},
          {"prior_offset_m", prior},
          {"ping_time_s", o.ping_time_s},
          {"velocity_mps", {o.velocity_end_mps.x(), o.velocity_end_mps.y()}},
          {"fix_deadline_ms", o.resources.fix_deadline_ms},
          {"leak_threshold_bytes_per_fix", o.resources.leak_threshold_bytes_per_fix},
          {"leak_min_fixes", o.resources.leak_min_fixes},
          {"leak_min_growth_bytes", o.resources.leak_min_growth_bytes}};
}

sweep::SweepOptions options_from(const nlohmann::json& j) {
  sweep::SweepOptions o;
  o.times = j.at("times").get<std::string>();
  if (!j.at("trigger_level").is_null()) o.trigger_level = j.at("trigger_level").get<double>();
  o.spacing_m = j.at("spacing_m").get<double>();
  if (!j.at("area").is_null()) o.area = j.at("area").get<std::array<double, 4>>();
  o.give_depth = j.at("give_depth").get<bool>();
  o.refine_levels = j.at("refine_levels").get<int>();
  o.tolerance.floor_m = j.at("tolerance_floor_m").get<double>();
  o.tolerance.k_sigma = j.at("tolerance_k_sigma").get<double>();
  o.tolerance.noise_sigma_s = j.at("noise_sigma_s").get<double>();
  o.seed = j.at("seed").get<uint64_t>();
  if (!j.at("prior_offset_m").is_null()) {
    const auto p = j.at("prior_offset_m").get<std::array<double, 3>>();
    o.prior_offset_m = Vec3(p[0], p[1], p[2]);
  }
  o.ping_time_s = j.at("ping_time_s").get<double>();
  if (j.contains("velocity_mps")) {  // manifests from before it existed: at rest
    const auto v = j.at("velocity_mps").get<std::array<double, 2>>();
    o.velocity_end_mps = Vec3(v[0], v[1], 0.0);
  }
  o.resources.fix_deadline_ms = j.at("fix_deadline_ms").get<double>();
  o.resources.leak_threshold_bytes_per_fix = j.at("leak_threshold_bytes_per_fix").get<double>();
  o.resources.leak_min_fixes = j.at("leak_min_fixes").get<int64_t>();
  o.resources.leak_min_growth_bytes = j.at("leak_min_growth_bytes").get<int64_t>();
  o.threads = 1;
  return o;
}

}  // namespace

std::string manifest_text(const SweepManifest& m) {
  const nlohmann::json j = {
      {"format", kFormat},
      {"fingerprint", m.fingerprint},
      {"shards", m.shards},
      {"estimator", {{"spec", m.estimator.spec}, {"options", m.estimator.options}}},
      {"estimator_identity", m.estimator_identity},
      {"options", options_json(m.options)},
      {"scenario_yaml", scenario_to_yaml(m.scenario)}};
  return j.dump(2) + "\n";
}

SweepManifest read_manifest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot be read (not a sharded sweep's folder?)");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(ss.str());
    if (j.at("format") != kFormat)
      throw InputError(file.string(), "format", "not a '" + std::string(kFormat) + "' manifest");
    SweepManifest m;
    m.fingerprint = j.at("fingerprint").get<std::string>();
    m.shards = j.at("shards").get<int>();
    m.estimator.spec = j.at("estimator").at("spec").get<std::string>();
    m.estimator.options = j.at("estimator").at("options").get<std::map<std::string, std::string>>();
    m.estimator_identity = j.at("estimator_identity").get<std::string>();
    m.options = options_from(j.at("options"));
    m.scenario = parse_scenario(j.at("scenario_yaml").get<std::string>(), file.string());
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("damaged manifest: ") + e.what());
  }
}

void commit_manifest(const std::filesystem::path& run_dir, const SweepManifest& m) {
  ensure_directory(run_dir);
  const std::filesystem::path path = manifest_path(run_dir);
  const std::string text = manifest_text(m);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) write_file_atomic(path, text);
  const SweepManifest there = read_manifest(path);
  if (there.fingerprint != m.fingerprint) {
    throw InputError(path.string(), "holds a sharded sweep with other options (fingerprint " +
                                        there.fingerprint + ", this one " + m.fingerprint +
                                        "); use another -o folder or the same options");
  }
  if (there.shards != m.shards) {
    throw InputError(path.string(), "holds a sweep in " + std::to_string(there.shards) +
                                        " shards, not " + std::to_string(m.shards) +
                                        "; use --shard K/" + std::to_string(there.shards));
  }
}

}  // namespace lblcheck::scale
