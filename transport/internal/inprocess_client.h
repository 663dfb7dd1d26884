// An EstimatorClient that calls an lblcheck_estimator_api table directly, in
// this process: a built-in estimator, or a plugin loaded with dlopen
// (`--in-process`). Fast and easy to debug, but a plugin that crashes takes
// the harness with it: the isolated transport (out_of_process.h) is the default.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "lblcheck/estimator_abi.h"
#include "transport/estimator_client.h"

namespace lblcheck {

// Checks a table before any call through it. Throws SetupError naming
// `origin` when the table is NULL, smaller than its header, of another ABI
// version (naming both versions), too small to hold the four functions, or
// missing a function. A table that ends before `capabilities` (built against
// the header before it was appended) is accepted: it declares nothing.
void check_estimator_api(const lblcheck_estimator_api* api, const std::string& origin);

// `builtin:NAME`. Throws SetupError for an unknown name (listing the builtins).
std::unique_ptr<EstimatorClient> open_builtin_estimator(std::string_view name,
                                                        const EstimatorOptions& options);

// Loads a plugin into this process. Throws SetupError when dlopen fails, the
// entry symbol is missing, or the table fails check_estimator_api.
std::unique_ptr<EstimatorClient> open_inprocess_plugin(const std::string& path,
                                                       const EstimatorOptions& options);

class InProcessClient final : public EstimatorClient {
 public:
  // `library` keeps a dlopen'ed plugin loaded while the table is in use
  // (empty for builtins); `spec` is how the user named the estimator.
  InProcessClient(const lblcheck_estimator_api* api, std::shared_ptr<void> library,
                  std::string spec, EstimatorOptions options);
  ~InProcessClient() override;
  InProcessClient(const InProcessClient&) = delete;
  InProcessClient& operator=(const InProcessClient&) = delete;

  void configure(const LblConfig& config) override;
  void reset() override;
  FixOutcome fix(const Ping& ping) override;
  std::string describe() const override;
  EstimatorIdentity identity() const override;
  EstimatorCapabilities capabilities() const override { return capabilities_; }

 private:
  void destroy_instance();
  FixOutcome fix_untimed(const Ping& ping);

  std::shared_ptr<void> library_;  // declared first: destroyed last
  const lblcheck_estimator_api* api_;
  std::string spec_;
  EstimatorOptions options_;
  EstimatorCapabilities capabilities_;  // from the table, read once
  lblcheck_estimator* instance_ = nullptr;
  uint32_t num_beacons_ = 0;
  // Set when the plugin reads one turnaround for all beacons and they differ.
  std::optional<LblConfig> common_turnaround_only_;
  // Reused between fixes so that a fix allocates nothing.
  lblcheck_ping ping_{};
  lblcheck_fix fix_{};
};

}  // namespace lblcheck
