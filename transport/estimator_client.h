// The harness's view of an estimator under test, whatever the transport:
// in-process (builtin or dlopen'ed plugin), isolated host process, exec:
// subprocess, or tcp:// peer. Every transport gives the same FixOutcome for
// the same pings; crashes and hangs of the estimator are outcomes (CRASH,
// TIMEOUT), not exceptions, so a sweep records them and goes on.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/ping.h"

namespace lblcheck {

namespace wire {
class VehicleHelm;
}

enum class FixKind {
  kOk,            // valid fix
  kNoFix,         // estimator declined (LBLCHECK_NO_FIX)
  kInvalidInput,  // estimator refused the input (LBLCHECK_INVALID_INPUT)
  kError,         // estimator reported an internal error (LBLCHECK_ERROR) or broke the contract
  kCrash,         // the estimator process died (signal, abort, exit) on this ping
  kTimeout,       // no answer within the per-fix deadline
  // The isolated estimator called what its sandbox denies (signalling or
  // tracing another process, leaving its process group, the network) and
  // was stopped (docs/reliability.md).
  kSandboxViolation,
};

const char* to_string(FixKind kind);

// Bits of FixOutcome::flags: the ABI's LBLCHECK_FLAG_* (same values).
enum FixFlag : uint32_t {
  kFlagOutlier = 1u << 0,    // a reply was judged an outlier and left out or down-weighted
  kFlagAmbiguous = 1u << 1,  // another position fits about as well; this is one of them
  kFlagDegraded = 1u << 2,   // reduced quality; shown, never an excuse
};
// "OUTLIER|AMBIGUOUS", "" for none.
std::string flags_to_string(uint32_t flags);

// What the transport saw of the link on one request, beyond FixKind's CRASH
// (the peer died or left) and TIMEOUT (no answer in time): typed, so that no
// caller has to read the reason text to tell a broken link from an answer.
enum class LinkStatus : uint8_t {
  kUp,           // the request crossed the link, or there is none (in-process)
  kGarbled,      // the answer broke the protocol: checksum, format, ids out of step,
                 // truncated or overlong; the estimator's own ERROR is not this
  kUnreachable,  // the link was down and could not be restarted or reconnected
};

struct FixOutcome {
  FixKind kind = FixKind::kError;
  // The position the estimator gave, present only with one. Every transport
  // refuses a non-finite one as a contract violation before callers see it;
  // has_position() is still the one test callers make, so that an outcome
  // built by hand (a test double, a decoded message) is read the same way.
  std::optional<Vec3> pos_end_m;
  std::optional<Eigen::Matrix3d> covariance_m2;
  std::string reason;         // shown in reports, never judged
  uint32_t flags = 0;         // FixFlag bits the estimator raised
  uint32_t used_beacons = 0;  // bit b: reply b was used; 0 = not reported
  // Wall time of this fix as the harness measured it (request to answer,
  // transport included); NaN when not measured.
  double latency_s = std::numeric_limits<double>::quiet_NaN();
  LinkStatus link = LinkStatus::kUp;

  bool has_position() const { return pos_end_m.has_value() && pos_end_m->allFinite(); }
};

// The position as three numbers, NaN without one: for the formats that always
// carry three (the wire's FIX, the ABI's lblcheck_fix) and a separate flag.
inline Vec3 position_or_nan(const FixOutcome& outcome) {
  return outcome.pos_end_m.value_or(Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
}

// The outcome is the link's failure, not an answer: no answer in time, an
// answer that broke the protocol, or no link to send on. A CRASH is not
// counted here: the peer is gone, which callers treat as the end at once.
bool link_failed(const FixOutcome& outcome);

// What the estimator promises (the ABI's LBLCHECK_CAP_* bits, the wire's
// READY capabilities). Nothing declared: judged by the defaults, which
// promise nothing beyond what every estimator owes.
struct EstimatorCapabilities {
  bool declared = false;         // the estimator declared anything at all
  bool stateless = false;        // a fix depends on its ping alone
  bool uses_prior = false;       // picks the root nearer the prior
  bool covariance = false;       // every OK fix carries a covariance
  bool no_depth = false;         // solves in 3-D without a depth reading
  bool flags = false;            // raises the FixFlag bits as documented
  int max_beacons = 16;          // create() accepts layouts of up to this many beacons
  std::string describe() const;  // "stateless, covariance, ..." or "none declared"
};

// The estimator's own name and version, as results state them: what the
// plugin's ABI table declares (name, version), or what a wire peer said in
// its HELLO. Empty where the estimator does not say.
struct EstimatorIdentity {
  std::string name;
  std::string version;
};

struct EstimatorOptions {
  std::map<std::string, std::string> options;  // key=value, passed to create()
  uint64_t seed = 1;
  double fix_timeout_s = 1.0;  // per-fix deadline for out-of-process transports
  bool in_process = false;     // shared libraries: load into this process (speed, debugging)
};

class EstimatorClient {
 public:
  virtual ~EstimatorClient() = default;
  // (Re)creates the estimator for this configuration. Throws SetupError when
  // the estimator cannot be created at all (bad options, unreachable peer);
  // EstimatorSetupFailure (core/errors.h) when create() itself refused,
  // crashed or hung.
  virtual void configure(const LblConfig& config) = 0;
  virtual void reset() = 0;
  virtual FixOutcome fix(const Ping& ping) = 0;
  // Fixes for many pings, in order. Out-of-process transports pipeline them
  // (send many, then read) so a batch is not bound by one round trip per fix.
  virtual std::vector<FixOutcome> fix_batch(std::span<const Ping> pings) {
    std::vector<FixOutcome> out;
    out.reserve(pings.size());
    for (const Ping& ping : pings) {
      out.push_back(fix(ping));
    }
    return out;
  }
  virtual std::string describe() const = 0;  // spec and estimator name/version
  // The estimator's name and version (valid after the first configure()).
  virtual EstimatorIdentity identity() const { return {}; }
  // What the estimator declared (valid after the first configure()).
  virtual EstimatorCapabilities capabilities() const { return {}; }
  // Resident memory of the process running the estimator, in bytes, where it
  // is a process of its own (isolated host, exec:); nullopt otherwise.
  virtual std::optional<int64_t> resident_bytes() const { return std::nullopt; }
  // Whether the estimator can steer: the vehicle software's helm
  // (transport/vehicle_helm.h) where it speaks the wire protocol, which can
  // carry a mission plan and set-points; nullptr for an estimator that can
  // only make fixes (builtin:NAME, an in-process plugin). A peer behind the
  // helm may still refuse the plan (VehicleHelm::send_plan).
  virtual wire::VehicleHelm* steering() { return nullptr; }
};

// Opens an estimator by spec: builtin:NAME | PATH.so | exec:COMMAND | tcp://HOST:PORT.
// Throws SetupError with a clear message (missing file, missing symbol, ABI
// version mismatch naming both versions, unreachable host).
std::unique_ptr<EstimatorClient> open_estimator(const std::string& spec,
                                                const EstimatorOptions& options);

}  // namespace lblcheck
