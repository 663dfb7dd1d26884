// builtin:reference — the correct, robust estimator of the harness (see
// reference_solver.h for what it does and why), behind the C ABI.
// Options: outlier_rms_m, range_sigma_m, max_iterations, max_range_m.
#include <array>
#include <cmath>
#include <cstring>
#include <memory>

#include "estimators/internal/abi_adapter.h"
#include "estimators/internal/builtin_tables.h"
#include "estimators/internal/numeric_options.h"
#include "estimators/reference_solver.h"

namespace lblcheck::estimators {
namespace {

constexpr std::array<NumericOption, 4> kReferenceOptions{{
    {"outlier_rms_m", 1.0, 0.0, 1e6},
    {"range_sigma_m", 0.015, 0.0, 1e3},
    {"max_iterations", 30.0, 1.0, 1000.0},
    {"max_range_m", 100000.0, 1.0, 1e8},
}};

bool has_option(const lblcheck_config& config, const char* key) {
  for (uint32_t o = 0; o < config.num_options && o < LBLCHECK_MAX_OPTIONS; ++o)
    if (std::strncmp(config.options[o].key, key, LBLCHECK_OPTION_LEN) == 0) return true;
  return false;
}

// What it promises (docs/estimators.md, "Flags and capabilities"): no state
// between pings, the prior picks the mirror root, a covariance on every fix,
// 3-D without a depth, and the flags raised above.
constexpr uint32_t kCapabilities = LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_USES_PRIOR |
                                   LBLCHECK_CAP_COVARIANCE | LBLCHECK_CAP_NO_DEPTH |
                                   LBLCHECK_CAP_FLAGS;

class ReferenceEstimator {
 public:
  static std::unique_ptr<ReferenceEstimator> create(const lblcheck_config& config,
                                                    std::string& error) {
    auto self = std::make_unique<ReferenceEstimator>();
    std::array<double, kReferenceOptions.size()> values{};
    error = parse_numeric_options(config, kReferenceOptions, values);
    if (error.empty()) error = read_beacons(config, self->beacons_);
    if (!error.empty()) return nullptr;
    self->settings_.outlier_rms_m = values[0];
    // The covariance's range noise: an explicit range_sigma_m option wins;
    // else the harness's stated timing noise, in metres at the configured
    // sound speed; else the option's default.
    self->settings_.range_sigma_m = values[1];
    if (!has_option(config, "range_sigma_m") && config.timing_sigma_s > 0.0 &&
        std::isfinite(config.timing_sigma_s * config.sound_speed_mps))
      self->settings_.range_sigma_m = config.timing_sigma_s * std::abs(config.sound_speed_mps);
    self->settings_.max_iterations = static_cast<int>(values[2]);
    self->settings_.max_range_m = values[3];
    return self;
  }

  void reset() {}  // no state kept between pings: every fix is a fresh start

  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    RangeSet ranges;
    std::string reason;
    if (read_ranges(beacons_, ping, settings_.max_range_m, ranges, reason) != LBLCHECK_OK) {
      decline(out, LBLCHECK_INVALID_INPUT, reason);
      return;
    }
    const ReferenceSolution solution = solve_reference(ranges, settings_);
    if (solution.status != LBLCHECK_OK) {
      decline(out, solution.status, solution.reason);
      return;
    }
    accept(out, solution.pos_end_m, solution.reason);
    set_used_beacons(out, solution.used_beacons);
    if (solution.rejected_beacon >= 0) raise_flags(out, LBLCHECK_FLAG_OUTLIER);
    if (solution.ambiguous) raise_flags(out, LBLCHECK_FLAG_AMBIGUOUS);
    out.has_covariance = 1;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.covariance[3 * r + c] = solution.covariance_m2(r, c);
  }

 private:
  BeaconArray beacons_;
  ReferenceSettings settings_;
};

constexpr lblcheck_estimator_api kReferenceTable = AbiAdapter<ReferenceEstimator>::table(
    "reference", "1.0.0", kCapabilities, LBLCHECK_MAX_BEACONS);

}  // namespace

const lblcheck_estimator_api* reference_estimator_api() {
  return &kReferenceTable;
}

}  // namespace lblcheck::estimators
