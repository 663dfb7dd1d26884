#include "transport/abi_convert.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>

#include <Eigen/Eigenvalues>

#include "core/config_limits.h"
#include "core/errors.h"

namespace lblcheck {

static_assert(kMaxConfigBeacons == LBLCHECK_MAX_BEACONS,
              "scenario files are refused beyond the beacons the ABI carries");

namespace {

void copy_option_text(const std::string& text, char (&buffer)[LBLCHECK_OPTION_LEN],
                      const std::string& what) {
  if (text.size() > LBLCHECK_OPTION_LEN - 1)
    throw SetupError("estimator option " + what + " is " + std::to_string(text.size()) +
                     " characters; the plugin ABI allows at most " +
                     std::to_string(LBLCHECK_OPTION_LEN - 1));
  std::memcpy(buffer, text.data(), text.size());
  buffer[text.size()] = '\0';
}

std::string bounded(const char* text, size_t capacity) {
  return std::string(text, strnlen(text, capacity));
}

FixOutcome violation(const std::string& what, const std::string& estimator_reason) {
  FixOutcome out;
  out.kind = FixKind::kError;
  out.reason = "contract violation: " + what;
  if (!estimator_reason.empty()) out.reason += " (estimator said: " + estimator_reason + ")";
  return out;
}

#define LBLCHECK_COVERS LBLCHECK_STRUCT_COVERS

// A covariance must be what a covariance can be: symmetric (to 1e-9 of its
// largest entry, for rounding) and positive semi-definite (no eigenvalue
// below -1e-9 times the largest). Returns what is wrong, or empty.
std::string covariance_defect(const Eigen::Matrix3d& cov) {
  const double largest = cov.cwiseAbs().maxCoeff();
  if (largest == 0.0) return {};
  constexpr double kRelativeTolerance = 1e-9;
  const double asymmetry = (cov - cov.transpose()).cwiseAbs().maxCoeff();
  char text[160];
  if (asymmetry > kRelativeTolerance * largest) {
    std::snprintf(
        text, sizeof(text),
        "a covariance that is not symmetric (entries differ by %.3g m^2, largest %.3g m^2)",
        asymmetry, largest);
    return text;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  const double scale = std::max(std::abs(lambda(0)), std::abs(lambda(2)));
  if (lambda(0) < -kRelativeTolerance * scale) {
    std::snprintf(text, sizeof(text),
                  "a covariance that is not positive semi-definite (eigenvalue %.3g m^2)",
                  lambda(0));
    return text;
  }
  return {};
}

}  // namespace

void clear_abi_fix(lblcheck_fix& fix) {
  std::memset(&fix, 0, sizeof(fix));
  fix.struct_size = sizeof(fix);
  fix.status = LBLCHECK_ERROR;
}

EstimatorCapabilities capabilities_from_bits(uint32_t capabilities, uint32_t max_beacons) {
  EstimatorCapabilities out;
  out.declared = capabilities != 0 || max_beacons != 0;
  out.stateless = (capabilities & LBLCHECK_CAP_STATELESS) != 0;
  out.uses_prior = (capabilities & LBLCHECK_CAP_USES_PRIOR) != 0;
  out.covariance = (capabilities & LBLCHECK_CAP_COVARIANCE) != 0;
  out.no_depth = (capabilities & LBLCHECK_CAP_NO_DEPTH) != 0;
  out.flags = (capabilities & LBLCHECK_CAP_FLAGS) != 0;
  out.max_beacons = max_beacons == 0
                        ? LBLCHECK_MAX_BEACONS
                        : static_cast<int>(std::min<uint32_t>(max_beacons, LBLCHECK_MAX_BEACONS));
  return out;
}

uint32_t capability_bits(const EstimatorCapabilities& c) {
  if (!c.declared) return 0;
  return (c.stateless ? LBLCHECK_CAP_STATELESS : 0u) |
         (c.uses_prior ? LBLCHECK_CAP_USES_PRIOR : 0u) |
         (c.covariance ? LBLCHECK_CAP_COVARIANCE : 0u) | (c.no_depth ? LBLCHECK_CAP_NO_DEPTH : 0u) |
         (c.flags ? LBLCHECK_CAP_FLAGS : 0u);
}

uint32_t declared_max_beacons(const EstimatorCapabilities& c) {
  return c.declared ? static_cast<uint32_t>(c.max_beacons) : 0u;
}

EstimatorCapabilities capabilities_of(const lblcheck_estimator_api& api) {
  const uint32_t bits = LBLCHECK_COVERS(api.struct_size, lblcheck_estimator_api, capabilities)
                            ? api.capabilities
                            : 0u;
  const uint32_t max_beacons =
      LBLCHECK_COVERS(api.struct_size, lblcheck_estimator_api, max_beacons) ? api.max_beacons : 0u;
  return capabilities_from_bits(bits, max_beacons);
}

lblcheck_config to_abi_config(const LblConfig& config, const EstimatorOptions& options) {
  if (config.beacons.empty()) throw SetupError("the configuration has no beacons");
  if (config.beacons.size() > LBLCHECK_MAX_BEACONS)
    throw SetupError("the configuration has " + std::to_string(config.beacons.size()) +
                     " beacons; the plugin ABI allows at most " +
                     std::to_string(LBLCHECK_MAX_BEACONS));
  if (options.options.size() > LBLCHECK_MAX_OPTIONS)
    throw SetupError(std::to_string(options.options.size()) +
                     " estimator options; the plugin ABI allows at most " +
                     std::to_string(LBLCHECK_MAX_OPTIONS));
  lblcheck_config out;
  std::memset(&out, 0, sizeof(out));
  out.struct_size = sizeof(out);
  out.num_beacons = static_cast<uint32_t>(config.beacons.size());
  for (size_t i = 0; i < config.beacons.size(); ++i) {
    const Vec3& p = config.beacons[i].pos_end_m;
    out.beacons[i] = lblcheck_beacon{p.x(), p.y(), p.z()};
    out.beacon_turnaround_s[i] = turnaround_of(config, i);
    out.beacon_reply_channel[i] = config.beacons[i].reply_channel;
  }
  out.sound_speed_mps = config.sound_speed_mps;
  out.turnaround_s = config.turnaround_s;
  out.seed = options.seed;
  out.timing_sigma_s = config.timing_sigma_s;
  out.one_way_ranging = config.one_way ? 1 : 0;
  out.num_options = static_cast<uint32_t>(options.options.size());
  size_t o = 0;
  for (const auto& [key, value] : options.options) {
    if (key.empty()) throw SetupError("an estimator option has an empty key");
    copy_option_text(key, out.options[o].key, "key '" + key.substr(0, 40) + "'");
    copy_option_text(value, out.options[o].value, "'" + key + "' value");
    ++o;
  }
  return out;
}

AbiConfigContents from_abi_config(const lblcheck_config& config) {
  AbiConfigContents out;
  const uint32_t n = std::min<uint32_t>(config.num_beacons, LBLCHECK_MAX_BEACONS);
  for (uint32_t i = 0; i < n; ++i) {
    const lblcheck_beacon& b = config.beacons[i];
    Beacon beacon{std::to_string(i + 1), Vec3(b.x_m, b.y_m, b.z_m)};
    if (LBLCHECK_COVERS(config.struct_size, lblcheck_config, beacon_reply_channel)) {
      beacon.turnaround_s = config.beacon_turnaround_s[i];
      beacon.reply_channel = config.beacon_reply_channel[i];
    }
    out.config.beacons.push_back(std::move(beacon));
  }
  out.config.sound_speed_mps = config.sound_speed_mps;
  out.config.turnaround_s = config.turnaround_s;
  out.seed = config.seed;
  if (LBLCHECK_COVERS(config.struct_size, lblcheck_config, timing_sigma_s))
    out.config.timing_sigma_s = config.timing_sigma_s;
  if (LBLCHECK_COVERS(config.struct_size, lblcheck_config, one_way_ranging))
    out.config.one_way = config.one_way_ranging != 0;
  const uint32_t num_options = std::min<uint32_t>(config.num_options, LBLCHECK_MAX_OPTIONS);
  for (uint32_t o = 0; o < num_options; ++o)
    out.options[bounded(config.options[o].key, LBLCHECK_OPTION_LEN)] =
        bounded(config.options[o].value, LBLCHECK_OPTION_LEN);
  return out;
}

std::optional<std::string> to_abi_ping(const Ping& ping, uint32_t num_beacons, lblcheck_ping& out) {
  if (ping.twtt_s.size() != num_beacons)
    return "lblcheck: the ping has " + std::to_string(ping.twtt_s.size()) +
           " reply times but the estimator was configured with " + std::to_string(num_beacons) +
           " beacons";
  out.struct_size = sizeof(out);
  out.num_beacons = num_beacons;
  out.t_s = ping.t_s;
  for (uint32_t i = 0; i < num_beacons; ++i) out.twtt_s[i] = ping.twtt_s[i];
  for (uint32_t i = num_beacons; i < LBLCHECK_MAX_BEACONS; ++i)
    out.twtt_s[i] = std::numeric_limits<double>::quiet_NaN();
  out.has_depth = ping.depth_m.has_value() ? 1 : 0;
  out.depth_m = ping.depth_m.value_or(0.0);
  out.has_prior = ping.prior_pos_end_m.has_value() ? 1 : 0;
  const Vec3 prior = ping.prior_pos_end_m.value_or(Vec3::Zero());
  out.prior_x_m = prior.x();
  out.prior_y_m = prior.y();
  out.prior_z_m = prior.z();
  return std::nullopt;
}

Ping from_abi_ping(const lblcheck_ping& ping) {
  Ping out;
  out.t_s = ping.t_s;
  const uint32_t n = std::min<uint32_t>(ping.num_beacons, LBLCHECK_MAX_BEACONS);
  out.twtt_s.assign(ping.twtt_s, ping.twtt_s + n);
  if (ping.has_depth) out.depth_m = ping.depth_m;
  if (ping.has_prior) out.prior_pos_end_m = Vec3(ping.prior_x_m, ping.prior_y_m, ping.prior_z_m);
  return out;
}

FixKind fix_kind_from_status(int32_t status) {
  switch (status) {
    case LBLCHECK_OK:
      return FixKind::kOk;
    case LBLCHECK_NO_FIX:
      return FixKind::kNoFix;
    case LBLCHECK_INVALID_INPUT:
      return FixKind::kInvalidInput;
    default:
      return FixKind::kError;
  }
}

FixOutcome from_abi_fix(const lblcheck_fix& fix) {
  std::string reason = bounded(fix.reason, LBLCHECK_REASON_LEN);
  if (fix.status < LBLCHECK_OK || fix.status > LBLCHECK_ERROR)
    return violation("unknown status " + std::to_string(fix.status), reason);
  const bool ok = fix.status == LBLCHECK_OK;
  if (ok && !fix.valid) return violation("status OK without a position", reason);
  if (!ok && fix.valid) return violation("a position with a status other than OK", reason);
  FixOutcome out;
  out.kind = fix_kind_from_status(fix.status);
  out.reason = std::move(reason);
  if (!ok) return out;
  const Vec3 pos(fix.x_m, fix.y_m, fix.z_m);
  if (!pos.allFinite()) {
    char text[160];
    std::snprintf(text, sizeof(text), "a valid fix with a non-finite position (%g, %g, %g)",
                  pos.x(), pos.y(), pos.z());
    return violation(text, out.reason);
  }
  if (fix.has_covariance) {
    const Eigen::Matrix3d cov =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(fix.covariance);
    if (!cov.allFinite()) return violation("a non-finite covariance", out.reason);
    if (const std::string defect = covariance_defect(cov); !defect.empty())
      return violation(defect, out.reason);
    out.covariance_m2 = cov;
  }
  const uint32_t flags = LBLCHECK_COVERS(fix.struct_size, lblcheck_fix, flags) ? fix.flags : 0u;
  if ((flags & ~kKnownFixFlags) != 0) {
    char text[80];
    std::snprintf(text, sizeof(text), "unknown flag bits 0x%x", flags & ~kKnownFixFlags);
    return violation(text, out.reason);
  }
  out.flags = flags;
  out.used_beacons =
      LBLCHECK_COVERS(fix.struct_size, lblcheck_fix, used_beacons) ? fix.used_beacons : 0u;
  out.pos_end_m = pos;
  return out;
}

}  // namespace lblcheck
