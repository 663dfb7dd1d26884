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
// than OK, a non-finite position or covariance. The reason is read up to
// LBLCHECK_REASON_LEN even when the estimator forgot the NUL.
FixOutcome from_abi_fix(const lblcheck_fix& fix);

// The FixKind for an ABI status (kError for values outside the enum).
FixKind fix_kind_from_status(int32_t status);

}  // namespace lblcheck
