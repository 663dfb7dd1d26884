// Between the harness's C++ types and the plugin ABI's C structs. Used by
// the in-process client and by the plugin host process, so that every
// transport packs a config and a ping the same way and judges a returned
// fix against the same contract.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "core/ping.h"
#include "lblcheck/estimator_abi.h"
#include "transport/estimator_client.h"

namespace lblcheck {

// Packs a configuration. Throws SetupError when it cannot be expressed in
// ABI 1: no beacons, more than LBLCHECK_MAX_BEACONS, more than
// LBLCHECK_MAX_OPTIONS options, an empty key, a key or value longer than
// LBLCHECK_OPTION_LEN - 1 characters. Values themselves (NaN coordinates,
// a negative sound speed) are passed through: judging them is the estimator's job.
lblcheck_config to_abi_config(const LblConfig& config, const EstimatorOptions& options);

// The contents of a packed configuration (for the plugin host and tests).
// Beacons are named "1", "2", ... in order.
// timing_sigma_s is read only when config.struct_size covers it (0 otherwise).
struct AbiConfigContents {
  LblConfig config;
  std::map<std::string, std::string> options;
  uint64_t seed = 0;
};
AbiConfigContents from_abi_config(const lblcheck_config& config);

// Packs a ping for an estimator configured with num_beacons beacons. Returns
// the reason when the ping cannot be sent (its number of reply times differs
// from num_beacons): the caller then reports kInvalidInput without calling
// the estimator. Non-finite times, depths and priors are passed through.
std::optional<std::string> to_abi_ping(const Ping& ping, uint32_t num_beacons, lblcheck_ping& out);

Ping from_abi_ping(const lblcheck_ping& ping);

// Judges a fix returned by an estimator against the ABI contract. A fix that
// breaks it becomes kError with a reason starting "contract violation:": an
// unknown status, OK without a position, a position with a status other
// than OK, a non-finite position or covariance, a covariance that is not
// symmetric or not positive semi-definite, unknown flag bits on an OK fix.
// The reason is read up to LBLCHECK_REASON_LEN even when the estimator
// forgot the NUL. flags and used_beacons are read only when fix.struct_size
// (the size the plugin could write) covers them; on a fix that is not OK
// they are ignored.
FixOutcome from_abi_fix(const lblcheck_fix& fix);

// A fix struct as the host hands it to fix(): every field zero (the
// appended ones included, so a plugin that does not know them leaves "nothing
// to say"), status ERROR, struct_size = sizeof(lblcheck_fix).
void clear_abi_fix(lblcheck_fix& fix);

// The LBLCHECK_FLAG_* bits this ABI defines.
inline constexpr uint32_t kKnownFixFlags =
    LBLCHECK_FLAG_OUTLIER | LBLCHECK_FLAG_AMBIGUOUS | LBLCHECK_FLAG_DEGRADED;

// What an API table declared: `capabilities` and `max_beacons` are read only
// when api.struct_size covers them, else nothing is declared.
EstimatorCapabilities capabilities_of(const lblcheck_estimator_api& api);
// From the raw ABI values (the wire carries these): declared when either is
// nonzero; max_beacons 0 means LBLCHECK_MAX_BEACONS. Unknown bits are ignored.
EstimatorCapabilities capabilities_from_bits(uint32_t capabilities, uint32_t max_beacons);
// Back to the raw values: (0, 0) when nothing is declared.
uint32_t capability_bits(const EstimatorCapabilities& capabilities);
uint32_t declared_max_beacons(const EstimatorCapabilities& capabilities);

// The FixKind for an ABI status (kError for values outside the enum).
FixKind fix_kind_from_status(int32_t status);

}  // namespace lblcheck
