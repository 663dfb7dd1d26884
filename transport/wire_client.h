// The harness side of the wire protocol (docs/protocol.md), shared by every
// out-of-process transport: a WireClient drives one estimator peer over a
// WireLink (a child process's pipes, or a socket). It pipelines pings, puts a
// deadline on every request, turns a dead, hung or babbling peer into CRASH,
// TIMEOUT or ERROR outcomes, and restarts the link (re-handshake, re-CONFIG)
// on the next request.
#pragma once

#include <sys/types.h>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "transport/estimator_client.h"
#include "transport/latency_window.h"
#include "transport/vehicle_helm.h"
#include "transport/wire_channel.h"
#include "transport/wire_messages.h"

namespace lblcheck::wire {

// A byte stream to one estimator peer. The destructor ends it: a process is
// killed and reaped, a socket closed.
class WireLink {
 public:
  virtual ~WireLink() = default;
  virtual int read_fd() const = 0;
  virtual int write_fd() const = 0;
  virtual bool is_socket() const = 0;
  // Why the stream closed, e.g. "plugin host killed by signal 11 (SIGSEGV)" or
  // "peer disconnected". May wait briefly to reap a dying process.
  virtual std::string closed_reason() = 0;
  // After BYE: lets the peer end on its own for a moment, then forces it.
  virtual void close_gracefully() = 0;
  // The estimator's process, where the link is a child of the harness (its
  // resident memory is then measurable); -1 otherwise.
  virtual pid_t process_id() const { return -1; }
  // Readable once the peer process has ended (a pidfd), -1 when not a child.
  virtual int exit_fd() const { return -1; }
  // After closed_reason(): the peer was stopped by its sandbox for a call it
  // denies (SANDBOX_VIOLATION), not crashed.
  virtual bool ended_by_sandbox() const { return false; }
};

// Opens a fresh link (starts the process, connects the socket); throws
// SetupError with a clear message when that is impossible.
using WireLinkOpener = std::function<std::unique_ptr<WireLink>()>;

struct WireClientSettings {
  std::string spec;  // how the user named the estimator, for messages
  WireLinkOpener open_link;
  EstimatorOptions options;
  double setup_timeout_s = 10.0;         // deadline for HELLO, CONFIG and RESET replies
  size_t pipeline_depth = 64;            // PINGs in flight during fix_batch
  std::string restart_verb = "restart";  // "reconnect" for tcp:// peers
  // A child process that may be started ahead of need: once the estimator
  // was restarted (a crash, a hang, a set-aside fix), the next one is
  // started while the current one works, so that a restart costs a
  // handshake, not a process start. Not for tcp:// (a peer may take one
  // connection at a time).
  bool start_spare = false;
  // The newest protocol version offered in HELLO. A peer that answers with
  // an older one it is spoken to in that one; one that refuses the offer
  // with ERROR version is opened again and offered version 1.
  uint32_t offered_protocol_version = kProtocolVersion;
};

class WireClient final : public EstimatorClient, public VehicleHelm {
 public:
  // Opens the link and shakes hands now, so a missing command, a refused
  // connection or a version mismatch is a SetupError at open time.
  explicit WireClient(WireClientSettings settings);
  ~WireClient() override;
  WireClient(const WireClient&) = delete;
  WireClient& operator=(const WireClient&) = delete;

  void configure(const LblConfig& config) override;
  // A crash, hang or protocol error in the estimator's reset() (bounded by
  // the fix deadline) becomes the outcome of the next fix, in place of it.
  void reset() override;
  FixOutcome fix(const Ping& ping) override;
  // Sends up to pipeline_depth pings before reading their fixes (ids match).
  std::vector<FixOutcome> fix_batch(std::span<const Ping> pings) override;
  // The adaptive deadline (docs/reliability.md, "Hangs"): once enough fixes
  // were answered, a fix with no answer by 20 x their p99 (at least 20 ms)
  // whose process is sleeping, not computing, is set aside with its process
  // and decided by the full fix_timeout_s; the next request starts a fresh
  // process. Child processes only (isolated host, exec:): a tcp:// peer may
  // serve one connection at a time, and its CPU cannot be read, so it is
  // always waited for.
  FixAttempt fix_or_set_aside(const Ping& ping) override;
  std::string describe() const override;
  EstimatorIdentity identity() const override;
  // What the peer's READY declared (version 2); none declared from a version-1 peer.
  EstimatorCapabilities capabilities() const override { return capabilities_; }
  // Of a child process (isolated host, exec:) from /proc; nullopt for a socket peer.
  std::optional<int64_t> resident_bytes() const override;

  // The protocol version of the current session (0 before the first).
  uint32_t protocol_version() const { return session_version_; }
  // How many links were used so far (process starts, connections): a
  // restart uses one, a refused CONFIG does not; a spare counts once used.
  uint64_t links_opened() const { return links_opened_; }
  // The peer's process id when it is a child process, else -1.
  pid_t peer_process_id() const { return link_ ? link_->process_id() : -1; }

  // Closed-loop HIL (docs/protocol.md, "Closed-loop HIL"): every wire peer
  // is offered the helm; one that only makes fixes refuses the plan.
  VehicleHelm* steering() override { return this; }
  void send_plan(const PlanHeader& header, const std::vector<Vec3>& waypoints_end_m) override;
  HelmAnswer helm(const NavRequest& sensors) override;

  // The peer's HELLO: software and version (for reports).
  const std::string& peer_software() const { return peer_software_; }
  // The latencies of answered fixes the adaptive deadline is taken from.
  const LatencyWindow& latencies() const { return *latencies_; }

 private:
  struct Reply;
  class Late;
  static Reply read_reply(WireChannel& channel, WireLink& link, Clock::time_point deadline);
  Reply await_reply(Clock::time_point deadline);
  // The FixOutcome of one ping's reply; *lost_sync when the stream is no
  // longer usable (the estimator is then restarted).
  static FixOutcome outcome_of(const Reply& reply, uint64_t expected_id,
                               const std::string& timeout_reason, bool* lost_sync);
  std::string fix_timeout_reason() const;
  void connect_session();  // throws SetupError
  // One handshake offering `version`; false when the peer refused it with
  // ERROR version (the link is then dropped), *refusal holding its text.
  bool shake_hands(uint32_t version, std::string* refusal);
  void configure_session();  // throws SetupError
  void plan_session();       // throws SetupError
  // Waits for READY after a setup request and returns its description; else
  // drops the session and throws SetupError (`refused` words an ERROR reply).
  ReadyReply await_ready(const char* request,
                         const std::function<std::string(const ErrorReply&)>& refused);
  bool restart(std::string* why);
  void drop_session();
  // The spare link when there is one, else a new one; then, after a
  // restart, starts the next spare.
  std::unique_ptr<WireLink> next_link();
  Clock::time_point setup_deadline() const;
  // The ping as this session's peer must be sent it (wire protocol 3 or
  // not: see common_turnaround_only_).
  Ping as_sent(const Ping& ping) const {
    return common_turnaround_only_ ? with_common_turnaround(*config_, ping) : ping;
  }
  Clock::time_point fix_deadline() const;

  WireClientSettings settings_;
  std::unique_ptr<WireLink> link_;
  std::unique_ptr<WireChannel> channel_;
  std::unique_ptr<WireLink> spare_;
  std::optional<LblConfig> config_;
  std::optional<FixOutcome> reset_failure_;  // what reset() ended in, for the next fix
  std::optional<PlanHeader> plan_;
  std::vector<Vec3> plan_waypoints_end_m_;
  std::string peer_software_;
  EstimatorIdentity peer_identity_;  // HELLO's software and version
  std::string ready_description_;
  EstimatorCapabilities capabilities_;
  uint32_t offer_version_ = kProtocolVersion;  // lowered to 1 once a peer refused 2
  uint32_t session_version_ = 0;
  bool common_turnaround_only_ = false;  // the peer reads one turnaround for all beacons
  uint64_t links_opened_ = 0;
  uint64_t next_id_ = 1;
  std::string payload_;
  std::shared_ptr<LatencyWindow> latencies_ = std::make_shared<LatencyWindow>();
};

}  // namespace lblcheck::wire
