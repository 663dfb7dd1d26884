#include "transport/internal/inprocess_client.h"

#include <dlfcn.h>

#include <chrono>
#include <cstddef>

#include "core/errors.h"
#include "estimators/builtin_registry.h"
#include "transport/abi_convert.h"

namespace lblcheck {
namespace {

std::string describe_version(uint32_t version) {
  return "lblcheck ABI " + std::to_string(version);
}

}  // namespace

void check_estimator_api(const lblcheck_estimator_api* api, const std::string& origin) {
  if (api == nullptr)
    throw SetupError(origin +
                     ": " LBLCHECK_ENTRY_SYMBOL
                     " returned no table (the plugin may not "
                     "support " +
                     describe_version(LBLCHECK_ABI_VERSION) + ")");
  // Read the version only once the size says it is there.
  constexpr size_t kHeader = offsetof(lblcheck_estimator_api, abi_version) + sizeof(uint32_t);
  if (api->struct_size < kHeader)
    throw SetupError(origin + ": the estimator table is " + std::to_string(api->struct_size) +
                     " bytes, too small to hold an ABI version");
  if (api->abi_version != LBLCHECK_ABI_VERSION)
    throw SetupError(origin + " was built for " + describe_version(api->abi_version) +
                     ", this lblcheck speaks ABI " + std::to_string(LBLCHECK_ABI_VERSION));
  // A table from a plugin built against the header before capabilities were
  // appended ends at destroy: it declares nothing, and is fine.
  constexpr size_t kFunctions = offsetof(lblcheck_estimator_api, capabilities);
  if (api->struct_size < kFunctions)
    throw SetupError(origin + ": the estimator table is " + std::to_string(api->struct_size) +
                     " bytes, " + describe_version(LBLCHECK_ABI_VERSION) + " needs at least " +
                     std::to_string(kFunctions));
  if (api->create == nullptr || api->reset == nullptr || api->fix == nullptr ||
      api->destroy == nullptr)
    throw SetupError(origin +
                     ": the estimator table lacks a function (create, reset, fix, destroy)");
}

std::unique_ptr<EstimatorClient> open_builtin_estimator(std::string_view name,
                                                        const EstimatorOptions& options) {
  const lblcheck_estimator_api* api = find_builtin(name);
  if (api == nullptr) {
    std::string known;
    for (const std::string& n : builtin_names()) known += (known.empty() ? "" : ", ") + n;
    throw SetupError("unknown built-in estimator '" + std::string(name) + "' (known: " + known +
                     ")");
  }
  const std::string spec = "builtin:" + std::string(name);
  check_estimator_api(api, spec);
  return std::make_unique<InProcessClient>(api, nullptr, spec, options);
}

std::unique_ptr<EstimatorClient> open_inprocess_plugin(const std::string& path,
                                                       const EstimatorOptions& options) {
  // RTLD_NOW: an unresolved symbol fails here, with a message, not mid-sweep.
  // RTLD_LOCAL: two plugins' symbols cannot collide.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw SetupError(path + ": cannot load the plugin: " + (why ? why : "unknown dlopen error"));
  }
  std::shared_ptr<void> library(handle, [](void* h) { dlclose(h); });
  dlerror();  // clear any stale error before dlsym
  void* symbol = dlsym(handle, LBLCHECK_ENTRY_SYMBOL);
  if (symbol == nullptr)
    throw SetupError(path + ": not an lblcheck plugin: no symbol " LBLCHECK_ENTRY_SYMBOL);
  const auto entry = reinterpret_cast<lblcheck_entry_fn>(symbol);
  const lblcheck_estimator_api* api = entry(LBLCHECK_ABI_VERSION);
  check_estimator_api(api, path);
  return std::make_unique<InProcessClient>(api, std::move(library), path, options);
}

InProcessClient::InProcessClient(const lblcheck_estimator_api* api, std::shared_ptr<void> library,
                                 std::string spec, EstimatorOptions options)
    : library_(std::move(library)),
      api_(api),
      spec_(std::move(spec)),
      options_(std::move(options)),
      capabilities_(capabilities_of(*api)) {}

InProcessClient::~InProcessClient() {
  destroy_instance();
}

void InProcessClient::destroy_instance() {
  if (instance_ != nullptr) api_->destroy(instance_);
  instance_ = nullptr;
  num_beacons_ = 0;
}

void InProcessClient::configure(const LblConfig& config) {
  const lblcheck_config packed = to_abi_config(config, options_);
  destroy_instance();
  char error[256] = {0};
  instance_ = api_->create(&packed, error, sizeof(error));
  if (instance_ == nullptr) {
    error[sizeof(error) - 1] = '\0';
    throw EstimatorSetupFailure(EstimatorSetupFailure::Kind::kRefused,
                                spec_ + ": the estimator refused the configuration: " +
                                    (error[0] ? error : "no reason given"));
  }
  num_beacons_ = packed.num_beacons;
  // A plugin built before the config carried each beacon's delay reads
  // turnaround_s alone: it is given reply times moved to that one.
  common_turnaround_only_.reset();
  const bool reads_beacon_turnarounds =
      LBLCHECK_STRUCT_COVERS(api_->struct_size, lblcheck_estimator_api, config_size) &&
      LBLCHECK_STRUCT_COVERS(api_->config_size, lblcheck_config, beacon_turnaround_s);
  if (!reads_beacon_turnarounds && !turnarounds_agree(config)) common_turnaround_only_ = config;
}

void InProcessClient::reset() {
  if (instance_ != nullptr) api_->reset(instance_);
}

FixOutcome InProcessClient::fix(const Ping& ping) {
  // The wall time of the whole call (conversion and checks included), as the
  // out-of-process clients time theirs from request to answer.
  const auto start = std::chrono::steady_clock::now();
  FixOutcome out = fix_untimed(ping);
  out.latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

FixOutcome InProcessClient::fix_untimed(const Ping& ping) {
  if (instance_ == nullptr) {
    FixOutcome out;
    out.kind = FixKind::kError;
    out.reason = "lblcheck: fix() before configure()";
    return out;
  }
  const std::optional<std::string> refused =
      common_turnaround_only_
          ? to_abi_ping(with_common_turnaround(*common_turnaround_only_, ping), num_beacons_, ping_)
          : to_abi_ping(ping, num_beacons_, ping_);
  if (refused) {
    FixOutcome out;
    out.kind = FixKind::kInvalidInput;
    out.reason = *refused;
    return out;
  }
  clear_abi_fix(fix_);
  const auto started = std::chrono::steady_clock::now();
  const int32_t returned = api_->fix(instance_, &ping_, &fix_);
  const double latency_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  FixOutcome out;
  if (returned != fix_.status) {
    out.kind = FixKind::kError;
    out.reason = "contract violation: fix() returned " + std::to_string(returned) +
                 " but wrote status " + std::to_string(fix_.status);
  } else {
    out = from_abi_fix(fix_);
  }
  out.latency_s = latency_s;
  return out;
}

EstimatorIdentity InProcessClient::identity() const {
  return {api_->name != nullptr ? api_->name : "", api_->version != nullptr ? api_->version : ""};
}

std::string InProcessClient::describe() const {
  const char* name = api_->name != nullptr ? api_->name : "(unnamed)";
  const char* version = api_->version != nullptr ? api_->version : "(no version)";
  return spec_ + " (" + name + " " + version + ", in-process)";
}

}  // namespace lblcheck
