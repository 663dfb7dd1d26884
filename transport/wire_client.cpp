#include "transport/wire_client.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

#include "core/errors.h"
#include "core/number_text.h"
#include "lblcheck/estimator_abi.h"
#include "transport/abi_convert.h"
#include "transport/internal/process_tree.h"
#include "transport/internal/resident_memory.h"
#include "transport/wire_checksum.h"
#include "transport/wire_messages.h"

#ifndef LBLCHECK_VERSION
#define LBLCHECK_VERSION "unknown"
#endif

namespace lblcheck::wire {
namespace {

// A late fix whose process used more of a core than this while it was
// waited for is computing, not sleeping (docs/reliability.md, "Hangs").
constexpr double kComputingShare = 0.05;

FixOutcome failure(FixKind kind, std::string reason) {
  FixOutcome out;
  out.kind = kind;
  out.reason = std::move(reason);
  return out;
}

// An ERROR that is the link's, not the estimator's answer.
FixOutcome link_failure(LinkStatus link, std::string reason) {
  FixOutcome out = failure(FixKind::kError, std::move(reason));
  out.link = link;
  return out;
}

int32_t abi_status(FixKind kind) {
  switch (kind) {
    case FixKind::kOk:
      return LBLCHECK_OK;
    case FixKind::kNoFix:
      return LBLCHECK_NO_FIX;
    case FixKind::kInvalidInput:
      return LBLCHECK_INVALID_INPUT;
    default:
      return LBLCHECK_ERROR;
  }
}

// A fix that crossed the wire is judged by the same ABI contract as an
// in-process plugin's (abi_convert.h), so every transport agrees on what a
// broken fix is. The reason is kept whole when the fix passes.
FixOutcome judge_by_contract(const FixOutcome& received) {
  lblcheck_fix fix{};
  fix.struct_size = sizeof fix;
  fix.status = abi_status(received.kind);
  fix.valid = received.pos_end_m ? 1 : 0;
  const Vec3 pos_end_m = position_or_nan(received);
  fix.x_m = pos_end_m.x();
  fix.y_m = pos_end_m.y();
  fix.z_m = pos_end_m.z();
  fix.has_covariance = received.covariance_m2.has_value() ? 1 : 0;
  if (received.covariance_m2) {
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        fix.covariance[row * 3 + col] = (*received.covariance_m2)(row, col);
      }
    }
  }
  fix.flags = received.flags;
  fix.used_beacons = received.used_beacons;
  const std::string clipped = received.reason.substr(0, LBLCHECK_REASON_LEN - 1);
  std::copy(clipped.begin(), clipped.end(), fix.reason);
  FixOutcome judged = from_abi_fix(fix);
  if (judged.reason == clipped) {
    judged.reason = received.reason;
  }
  return judged;
}

FixOutcome interpret_fix(std::string_view payload, uint64_t expected_id, bool* lost_sync) {
  std::string reason;
  switch (message_type(payload)) {
    case MessageType::kFix: {
      FixReply reply;
      if (!decode_fix(payload, &reply, &reason)) {
        return link_failure(LinkStatus::kGarbled, "protocol error: " + reason);
      }
      if (reply.id != expected_id) {
        *lost_sync = true;
        return link_failure(LinkStatus::kGarbled,
                            "protocol error: FIX for ping id " + std::to_string(reply.id) +
                                " where id " + std::to_string(expected_id) + " was expected");
      }
      return judge_by_contract(reply.outcome);
    }
    case MessageType::kError: {
      ErrorReply error;
      if (!decode_error(payload, &error, &reason)) {
        return link_failure(LinkStatus::kGarbled, "protocol error: " + reason);
      }
      const FixKind kind = error.code == "input" ? FixKind::kInvalidInput : FixKind::kError;
      return failure(kind, "estimator sent ERROR " + error.code + ": " + error.text);
    }
    default:
      return link_failure(LinkStatus::kGarbled,
                          "protocol error: expected FIX, got " + quote_for_reason(payload));
  }
}

}  // namespace

struct WireClient::Reply {
  enum class Status {
    kMessage,  // a checked payload
    kCorrupt,  // a line that failed its checksum: the stream is still in step
    kBroken,   // the stream is unusable (closed, truncated, overlong)
    kTimeout,
  };
  Status status = Status::kBroken;
  std::string_view payload;
  FixKind kind = FixKind::kError;
  std::string reason;
};

WireClient::WireClient(WireClientSettings settings)
    : settings_(std::move(settings)), offer_version_(settings_.offered_protocol_version) {
  connect_session();
}

WireClient::~WireClient() {
  if (spare_) {
    spare_->close_gracefully();  // never spoken to: its end of input ends it
  }
  if (!channel_) {
    return;
  }
  encode_bye(&payload_);
  channel_->send(payload_);
  channel_->flush(Clock::now() + std::chrono::milliseconds(200));
  link_->close_gracefully();
}

Clock::time_point WireClient::setup_deadline() const {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(settings_.setup_timeout_s));
}

Clock::time_point WireClient::fix_deadline() const {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(settings_.options.fix_timeout_s));
}

WireClient::Reply WireClient::read_reply(WireChannel& channel, WireLink& link,
                                         Clock::time_point deadline) {
  Reply reply;
  std::string_view line;
  switch (channel.next_line(deadline, &line)) {
    case ChannelEvent::kLine:
      if (unseal_line(line, &reply.payload, &reply.reason)) {
        reply.status = Reply::Status::kMessage;
      } else {
        reply.status = Reply::Status::kCorrupt;
        reply.reason = "protocol error: " + reply.reason;
      }
      return reply;
    case ChannelEvent::kTimeout:
      reply.status = Reply::Status::kTimeout;
      return reply;
    case ChannelEvent::kClosed:
      reply.reason = link.closed_reason();
      reply.kind = link.ended_by_sandbox() ? FixKind::kSandboxViolation : FixKind::kCrash;
      return reply;
    case ChannelEvent::kTruncated:
      reply.reason = "protocol error: truncated message " + quote_for_reason(channel.partial()) +
                     ", then " + link.closed_reason();
      return reply;
    case ChannelEvent::kTooLong:
      reply.reason =
          "protocol error: message longer than " + std::to_string(kMaxLineBytes) + " bytes";
      return reply;
  }
  return reply;
}

WireClient::Reply WireClient::await_reply(Clock::time_point deadline) {
  return read_reply(*channel_, *link_, deadline);
}

void WireClient::connect_session() {
  std::string refusal;
  if (shake_hands(offer_version_, &refusal)) {
    return;
  }
  if (offer_version_ > kOldestProtocolVersion) {
    // A version-1 peer refuses HELLO 2 and closes: open it again and offer
    // version 1, and keep offering that after a restart.
    const std::string first_refusal = refusal;
    offer_version_ = kOldestProtocolVersion;
    try {
      if (shake_hands(offer_version_, &refusal)) {
        return;
      }
    } catch (const SetupError& e) {
      // A listener that served one connection only: say why there was a second.
      throw SetupError(std::string(e.what()) + " (after the peer refused wire protocol " +
                       std::to_string(settings_.offered_protocol_version) + ": " + first_refusal +
                       "; a version-1 peer is opened again and offered 1)");
    }
  }
  if (refusal.starts_with(settings_.spec)) {
    throw SetupError(refusal);
  }
  throw SetupError(settings_.spec + ": " + refusal);
}

bool WireClient::shake_hands(uint32_t version, std::string* refusal) {
  drop_session();
  link_ = next_link();
  ++links_opened_;
  channel_ = std::make_unique<WireChannel>(link_->read_fd(), link_->write_fd(), link_->is_socket());
  channel_->watch_exit(link_->exit_fd());
  Hello mine;
  mine.protocol_version = version;
  mine.role = "harness";
  mine.software = "lblcheck";
  mine.software_version = LBLCHECK_VERSION;
  encode_hello(mine, &payload_);
  channel_->send(payload_);
  const Reply reply = await_reply(setup_deadline());
  const std::string where = settings_.spec + ": ";
  auto throw_after_drop = [&](const std::string& message) {
    drop_session();
    throw SetupError(message);
  };
  auto fail = [&](const std::string& why) { throw_after_drop(where + why); };
  if (reply.status == Reply::Status::kTimeout) {
    fail("no answer to the handshake (HELLO) within " + seconds_text(settings_.setup_timeout_s));
  }
  if (reply.status == Reply::Status::kBroken) {
    fail("the estimator ended before answering the handshake: " + reply.reason);
  }
  if (reply.status == Reply::Status::kCorrupt) {
    fail("the peer does not speak the lblcheck wire protocol: " + reply.reason);
  }
  std::string reason;
  ErrorReply error;
  if (message_type(reply.payload) == MessageType::kError &&
      decode_error(reply.payload, &error, &reason)) {
    if (error.code == "version") {
      drop_session();
      *refusal = error.text;
      return false;
    }
    // The host's message usually names the plugin already.
    if (error.text.starts_with(settings_.spec)) {
      throw_after_drop(error.text);
    }
    fail(error.text);
  }
  Hello theirs;
  if (!decode_hello(reply.payload, &theirs, &reason)) {
    fail("the peer does not speak the lblcheck wire protocol: expected HELLO, got " +
         quote_for_reason(reply.payload));
  }
  // The peer answers with the newest version it speaks up to the offer.
  if (theirs.protocol_version < kOldestProtocolVersion || theirs.protocol_version > version ||
      theirs.abi_version != LBLCHECK_ABI_VERSION) {
    fail("version mismatch: lblcheck speaks wire protocol " + std::to_string(version) +
         " with ABI " + std::to_string(LBLCHECK_ABI_VERSION) + ", the peer (" + theirs.software +
         " " + theirs.software_version + ") speaks wire protocol " +
         std::to_string(theirs.protocol_version) + " with ABI " +
         std::to_string(theirs.abi_version));
  }
  if (theirs.role != "estimator") {
    fail("the peer introduced itself as '" + theirs.role + "', not as an estimator");
  }
  session_version_ = theirs.protocol_version;
  peer_software_ = theirs.software + " " + theirs.software_version;
  peer_identity_ = {theirs.software, theirs.software_version};
  return true;
}

void WireClient::configure_session() {
  const LblConfig& config = *config_;
  ConfigHeader header;
  header.seed = settings_.options.seed;
  header.sound_speed_mps = config.sound_speed_mps;
  header.turnaround_s = config.turnaround_s;
  header.num_beacons = static_cast<uint32_t>(config.beacons.size());
  header.num_options = static_cast<uint32_t>(settings_.options.options.size());
  header.timing_sigma_s = config.timing_sigma_s;
  header.one_way = config.one_way;
  encode_config(header, &payload_, session_version_);
  channel_->send(payload_);
  for (uint32_t i = 0; i < header.num_beacons; ++i) {
    Beacon beacon = config.beacons[i];
    beacon.turnaround_s = turnaround_of(config, i);
    encode_beacon({i, beacon}, &payload_, session_version_);
    channel_->send(payload_);
  }
  // A peer that cannot be told each beacon's delay is told the config's and
  // given reply times moved to it (with_common_turnaround).
  common_turnaround_only_ = session_version_ < 3 && !turnarounds_agree(config);
  for (const auto& [key, value] : settings_.options.options) {
    encode_option({key, value}, &payload_);
    channel_->send(payload_);
  }
  const ReadyReply ready = await_ready("CONFIG", [](const ErrorReply& error) {
    return "the estimator could not be created: " + error.text;
  });
  ready_description_ = ready.description;
  capabilities_ = capabilities_from_bits(ready.capabilities, ready.max_beacons);
}

ReadyReply WireClient::await_ready(const char* request,
                                   const std::function<std::string(const ErrorReply&)>& refused) {
  const Reply reply = await_reply(setup_deadline());
  // The estimator's own failures while it is created (it refused, hung,
  // died or broke the protocol) are typed, so that sweeps and fuzzing record
  // them as the estimator's defects instead of ending the run as bad input.
  using Kind = EstimatorSetupFailure::Kind;
  const std::string name = request;
  const bool creating = name == "CONFIG";
  auto fail_as = [&](Kind kind, const std::string& why) {
    drop_session();
    if (creating) throw EstimatorSetupFailure(kind, settings_.spec + ": " + why);
    throw SetupError(settings_.spec + ": " + why);
  };
  if (reply.status == Reply::Status::kTimeout) {
    fail_as(Kind::kTimedOut,
            "no answer to " + name + " within " + seconds_text(settings_.setup_timeout_s));
  }
  if (reply.status != Reply::Status::kMessage) {
    fail_as(reply.kind == FixKind::kCrash || reply.kind == FixKind::kSandboxViolation
                ? Kind::kCrashed
                : Kind::kRefused,
            name + " failed: " + reply.reason);
  }
  std::string reason;
  ErrorReply error;
  if (message_type(reply.payload) == MessageType::kError &&
      decode_error(reply.payload, &error, &reason)) {
    // A refusal is the one reply to the request: the stream is still in
    // step and the peer alive, so the session is kept for the next request
    // (restarting a plugin host for every refused layout would make an
    // estimator that refuses many of them hundreds of times slower).
    if (creating)
      throw EstimatorSetupFailure(Kind::kRefused, settings_.spec + ": " + refused(error));
    throw SetupError(settings_.spec + ": " + refused(error));
  }
  ReadyReply ready;
  if (!decode_ready(reply.payload, &ready, &reason)) {
    // An unreadable answer to CONFIG: the estimator is broken, not refusing.
    fail_as(Kind::kCrashed, "protocol error: expected READY after " + name + ", got " +
                                quote_for_reason(reply.payload));
  }
  return ready;
}

void WireClient::configure(const LblConfig& config) {
  try {
    // The wire carries what the ABI carries: refuse what it cannot hold here,
    // with the in-process client's words (and every message stays in bounds).
    to_abi_config(config, settings_.options);
  } catch (const SetupError& e) {
    throw SetupError(settings_.spec + ": " + e.what());
  }
  config_ = config;
  reset_failure_.reset();  // a new estimator: an old reset()'s failure is not its
  try {
    if (!channel_) {
      connect_session();
    }
    configure_session();
  } catch (const SetupError&) {
    config_.reset();
    throw;
  }
}

void WireClient::reset() {
  reset_failure_.reset();
  if (!config_) {
    return;
  }
  // After a crash the estimator is restarted here, so that reset() is
  // exercised on every call (a crash in it must show each time, not every
  // other time).
  if (!channel_) {
    std::string why;
    if (!restart(&why)) {
      reset_failure_ = failure(FixKind::kError, settings_.restart_verb + " failed: " + why);
      return;
    }
  }
  encode_reset(&payload_);
  channel_->send(payload_);
  // reset() is bounded like a fix: a hang in it costs one fix deadline.
  const Reply reply = await_reply(fix_deadline());
  std::string description;
  std::string reason;
  if (reply.status == Reply::Status::kMessage &&
      decode_ready(reply.payload, &description, &reason)) {
    return;
  }
  // The estimator crashed, hung or broke the protocol in reset(): that is
  // its outcome for the next fix (a restarted estimator would hide it).
  FixOutcome failed;
  switch (reply.status) {
    case Reply::Status::kTimeout:
      failed =
          failure(FixKind::kTimeout,
                  "reset() did not answer within " + seconds_text(settings_.options.fix_timeout_s) +
                      " (stopped; " + settings_.restart_verb + " on the next fix)");
      break;
    case Reply::Status::kBroken:
      failed = failure(reply.kind, "in reset(): " + reply.reason);
      break;
    case Reply::Status::kCorrupt:
      failed = failure(FixKind::kError, "in reset(): " + reply.reason);
      break;
    case Reply::Status::kMessage:
      failed = failure(FixKind::kError, "protocol error: expected READY after RESET, got " +
                                            quote_for_reason(reply.payload));
      break;
  }
  reset_failure_ = std::move(failed);
  drop_session();  // unknown state: the next request restarts the estimator
}

bool WireClient::restart(std::string* why) {
  try {
    connect_session();
    configure_session();
    if (plan_) {
      plan_session();
    }
    return true;
  } catch (const SetupError& e) {
    *why = e.what();
    drop_session();
    return false;
  }
}

std::unique_ptr<WireLink> WireClient::next_link() {
  if (spare_ && spare_->exit_fd() >= 0) {
    // A spare that ended while it waited (killed from outside) is not used:
    // a fresh process would not have met its fate.
    pollfd ended{spare_->exit_fd(), POLLIN, 0};
    if (::poll(&ended, 1, 0) != 0) spare_.reset();
  }
  std::unique_ptr<WireLink> link = spare_ ? std::move(spare_) : settings_.open_link();
  if (settings_.start_spare && links_opened_ > 0) {
    try {
      spare_ = settings_.open_link();
    } catch (const SetupError&) {
      spare_.reset();  // the next restart opens its own and says why it cannot
    }
  }
  return link;
}

void WireClient::drop_session() {
  channel_.reset();
  link_.reset();
}

FixOutcome WireClient::outcome_of(const Reply& reply, uint64_t expected_id,
                                  const std::string& timeout_reason, bool* lost_sync) {
  switch (reply.status) {
    case Reply::Status::kMessage:
      return interpret_fix(reply.payload, expected_id, lost_sync);
    case Reply::Status::kCorrupt:
      return link_failure(LinkStatus::kGarbled, reply.reason);
    case Reply::Status::kTimeout:
      *lost_sync = true;
      return failure(FixKind::kTimeout, timeout_reason);
    case Reply::Status::kBroken:
      // Closed: the peer is gone (CRASH, or killed by its sandbox);
      // truncated or overlong: garbled.
      *lost_sync = true;
      return reply.kind == FixKind::kCrash || reply.kind == FixKind::kSandboxViolation
                 ? failure(reply.kind, reply.reason)
                 : link_failure(LinkStatus::kGarbled, reply.reason);
  }
  return failure(FixKind::kError, "unknown reply");
}

std::string WireClient::fix_timeout_reason() const {
  return "no answer within " + seconds_text(settings_.options.fix_timeout_s) + " (stopped; " +
         settings_.restart_verb + " on the next fix)";
}

FixOutcome WireClient::fix(const Ping& ping) {
  return std::move(fix_batch(std::span<const Ping>(&ping, 1)).front());
}

std::vector<FixOutcome> WireClient::fix_batch(std::span<const Ping> pings) {
  std::vector<FixOutcome> results(pings.size());
  if (!config_) {
    for (auto& r : results) {
      r = failure(FixKind::kError, settings_.spec + ": fix before configure");
    }
    return results;
  }
  // A ping the estimator could not be given is refused here, with the same
  // reason the in-process client gives, and never crosses the wire.
  std::vector<size_t> todo;
  todo.reserve(pings.size());
  lblcheck_ping packed{};
  const auto num_beacons = static_cast<uint32_t>(config_->beacons.size());
  for (size_t i = 0; i < pings.size(); ++i) {
    const Clock::time_point checked = Clock::now();
    if (std::optional<std::string> refused = to_abi_ping(pings[i], num_beacons, packed)) {
      results[i] = failure(FixKind::kInvalidInput, std::move(*refused));
      results[i].latency_s = std::chrono::duration<double>(Clock::now() - checked).count();
    } else {
      todo.push_back(i);
    }
  }
  size_t answered = 0;  // results of todo[0, answered) are final
  if (reset_failure_ && !todo.empty()) {
    results[todo[0]] = std::move(*reset_failure_);
    answered = 1;
  }
  reset_failure_.reset();
  size_t sent = answered;  // todo[answered, sent) are in flight, their ids in `ids`
  std::deque<uint64_t> ids;
  // A fix's latency runs from when its PING was sent or the previous answer
  // arrived, whichever is later: in a pipeline, the time the peer spent on it
  // plus the transport, not the time it waited behind the others.
  std::deque<Clock::time_point> sent_at;
  Clock::time_point previous_answer{};
  Clock::time_point deadline{};
  PingRequest request;
  while (answered < todo.size()) {
    FixOutcome& result = results[todo[answered]];
    if (!channel_) {
      std::string why;
      if (!restart(&why)) {
        result = link_failure(LinkStatus::kUnreachable, settings_.restart_verb + " failed: " + why);
        sent = ++answered;
        continue;
      }
    }
    if (sent == answered) {
      deadline = fix_deadline();
    }
    // Refill the window when it is half empty: pings go out in bursts, one
    // write for many, rather than one write per fix.
    const bool refill = sent - answered <= settings_.pipeline_depth / 2;
    while (refill && sent < todo.size() && sent - answered < settings_.pipeline_depth) {
      request.id = next_id_++;
      request.ping = as_sent(pings[todo[sent]]);
      encode_ping(request, &payload_);
      channel_->send(payload_);
      ids.push_back(request.id);
      sent_at.push_back(Clock::now());
      ++sent;
    }
    const Reply reply = await_reply(deadline);
    bool lost_sync = false;
    result = outcome_of(reply, ids.front(), fix_timeout_reason(), &lost_sync);
    // Timed only when an answer came: a crash or a timeout is a verdict.
    const Clock::time_point answered_at = Clock::now();
    if (reply.status == Reply::Status::kMessage || reply.status == Reply::Status::kCorrupt) {
      result.latency_s =
          std::chrono::duration<double>(answered_at - std::max(sent_at.front(), previous_answer))
              .count();
      if (reply.status == Reply::Status::kMessage) latencies_->add(result.latency_s);
    }
    previous_answer = answered_at;
    ++answered;
    ids.pop_front();
    sent_at.pop_front();
    deadline = fix_deadline();  // the next fix gets its own full deadline
    if (lost_sync) {
      // Pings still in flight are sent again to the restarted estimator.
      drop_session();
      ids.clear();
      sent_at.clear();
      sent = answered;
    }
  }
  return results;
}

// A set-aside fix: a thread of its own waits for the answer until the full
// deadline, exactly as fix() would, so that an answer is taken or refused by
// when it arrived, never by when the caller happens to ask.
class WireClient::Late final : public LateFix {
 public:
  Late(std::unique_ptr<WireLink> link, std::unique_ptr<WireChannel> channel, uint64_t id,
       Clock::time_point sent_at, Clock::time_point deadline, std::string timeout_reason,
       std::shared_ptr<LatencyWindow> latencies, pid_t pid, double cpu_s)
      : pid_(pid), cpu_s_(cpu_s), cpu_sampled_at_(Clock::now()) {
    waiter_ = std::thread([this, link = std::move(link), channel = std::move(channel), id, sent_at,
                           deadline, timeout_reason = std::move(timeout_reason),
                           latencies = std::move(latencies)]() mutable {
      const Reply reply = read_reply(*channel, *link, deadline);
      bool lost_sync = false;
      FixOutcome outcome = outcome_of(reply, id, timeout_reason, &lost_sync);
      if (reply.status == Reply::Status::kMessage || reply.status == Reply::Status::kCorrupt) {
        outcome.latency_s = std::chrono::duration<double>(Clock::now() - sent_at).count();
        if (reply.status == Reply::Status::kMessage) latencies->add(outcome.latency_s);
      }
      {
        std::lock_guard lock(mutex_);
        decided_ = std::move(outcome);
      }
      decided_cv_.notify_all();
      // The process had this one request: it is ended whatever it answered.
      channel.reset();
      link.reset();
    });
  }
  ~Late() override { waiter_.join(); }
  Late(const Late&) = delete;
  Late& operator=(const Late&) = delete;

  std::optional<FixOutcome> poll() override {
    std::lock_guard lock(mutex_);
    return decided_;
  }
  FixOutcome wait() override {
    std::unique_lock lock(mutex_);
    decided_cv_.wait(lock, [this] { return decided_.has_value(); });
    return *decided_;
  }
  bool computing() override {
    if (poll()) return false;
    const Clock::time_point now = Clock::now();
    const double since_s = std::chrono::duration<double>(now - cpu_sampled_at_).count();
    if (since_s < kCpuSampleEvery_s) return computing_;
    const std::optional<double> cpu_s = cpu_seconds_of_tree(pid_);
    if (!cpu_s || poll()) return false;  // ended meanwhile
    computing_ = *cpu_s - cpu_s_ > kComputingShare * since_s;
    cpu_s_ = *cpu_s;
    cpu_sampled_at_ = now;
    return computing_;
  }

 private:
  static constexpr double kCpuSampleEvery_s = 0.005;

  std::mutex mutex_;
  std::condition_variable decided_cv_;
  std::optional<FixOutcome> decided_;
  pid_t pid_;
  double cpu_s_;
  Clock::time_point cpu_sampled_at_;
  bool computing_ = false;
  std::thread waiter_;  // last: started once the members it uses exist
};

FixAttempt WireClient::fix_or_set_aside(const Ping& ping) {
  const double cap_s = settings_.options.fix_timeout_s;
  const double soon_s = latencies_->deadline_s(cap_s);
  const pid_t pid = link_ ? link_->process_id() : -1;
  lblcheck_ping packed{};
  if (!config_ || !channel_ || reset_failure_ || pid <= 0 || !(soon_s < cap_s) ||
      to_abi_ping(ping, static_cast<uint32_t>(config_->beacons.size()), packed)) {
    return {fix(ping), nullptr};
  }
  const std::optional<double> cpu_before_s = cpu_seconds_of_tree(pid);
  if (!cpu_before_s) return {fix(ping), nullptr};
  PingRequest request;
  request.id = next_id_++;
  request.ping = as_sent(ping);
  encode_ping(request, &payload_);
  channel_->send(payload_);
  const Clock::time_point sent_at = Clock::now();
  auto after = [&](double seconds) {
    return sent_at +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  };
  Reply reply = await_reply(after(soon_s));
  if (reply.status == Reply::Status::kTimeout) {
    // Late. A sleeping process (a hang in a wait, a page fault, a descheduled
    // moment) is set aside and judged by the full deadline on its own; one
    // that computes is waited for here, as without an adaptive deadline, so
    // that no set-aside process competes for a core with the work that goes on.
    const std::optional<double> cpu_late_s = cpu_seconds_of_tree(pid);
    const double waited_s = std::chrono::duration<double>(Clock::now() - sent_at).count();
    if (cpu_late_s && *cpu_late_s - *cpu_before_s <= kComputingShare * waited_s) {
      auto late =
          std::make_unique<Late>(std::move(link_), std::move(channel_), request.id, sent_at,
                                 after(cap_s), fix_timeout_reason(), latencies_, pid, *cpu_late_s);
      drop_session();
      return {FixOutcome{}, std::move(late)};
    }
    reply = await_reply(after(cap_s));
  }
  bool lost_sync = false;
  FixAttempt attempt;
  attempt.outcome = outcome_of(reply, request.id, fix_timeout_reason(), &lost_sync);
  if (reply.status == Reply::Status::kMessage || reply.status == Reply::Status::kCorrupt) {
    attempt.outcome.latency_s = std::chrono::duration<double>(Clock::now() - sent_at).count();
    if (reply.status == Reply::Status::kMessage) latencies_->add(attempt.outcome.latency_s);
  }
  if (lost_sync) drop_session();
  return attempt;
}

void WireClient::plan_session() {
  const PlanHeader& header = *plan_;
  encode_plan(header, &payload_);
  channel_->send(payload_);
  for (uint32_t i = 0; i < header.num_waypoints; ++i) {
    encode_waypoint({i, plan_waypoints_end_m_[i]}, &payload_);
    channel_->send(payload_);
  }
  await_ready("PLAN", [](const ErrorReply& error) {
    return "the vehicle software refused the mission plan (ERROR " + error.code + ": " +
           error.text + ")" +
           (error.code == "unsupported"
                ? "; closed-loop HIL needs vehicle software that answers PLAN and NAV with "
                  "set-points (docs/protocol.md, \"Closed-loop HIL\")"
                : "");
  });
}

void WireClient::send_plan(const PlanHeader& header, const std::vector<Vec3>& waypoints_end_m) {
  if (!config_) {
    throw SetupError(settings_.spec + ": send_plan before configure");
  }
  if (waypoints_end_m.size() < 2 || waypoints_end_m.size() > kMaxWaypoints) {
    throw SetupError(settings_.spec + ": a plan needs 2 to " + std::to_string(kMaxWaypoints) +
                     " waypoints, got " + std::to_string(waypoints_end_m.size()));
  }
  plan_ = header;
  plan_->num_waypoints = static_cast<uint32_t>(waypoints_end_m.size());
  plan_waypoints_end_m_ = waypoints_end_m;
  try {
    if (!channel_) {
      connect_session();
      configure_session();
    }
    plan_session();
  } catch (const SetupError&) {
    plan_.reset();
    throw;
  }
}

HelmAnswer WireClient::helm(const NavRequest& sensors) {
  HelmAnswer answer;
  if (!plan_) {
    answer.reason = settings_.spec + ": helm before send_plan";
    return answer;
  }
  if (!channel_) {
    std::string why;
    if (!restart(&why)) {
      answer.reason = settings_.restart_verb + " failed: " + why;
      return answer;
    }
  }
  NavRequest request = sensors;
  request.id = next_id_++;
  encode_nav(request, &payload_);
  channel_->send(payload_);
  const Reply reply = await_reply(fix_deadline());
  switch (reply.status) {
    case Reply::Status::kTimeout:
      answer.kind = FixKind::kTimeout;
      answer.reason = "no set-points (HELM) within " +
                      seconds_text(settings_.options.fix_timeout_s) + " of NAV";
      drop_session();
      return answer;
    case Reply::Status::kBroken:
      answer.kind = reply.kind;
      answer.reason = reply.reason;
      drop_session();
      return answer;
    case Reply::Status::kCorrupt:
      answer.reason = reply.reason;
      return answer;
    case Reply::Status::kMessage:
      break;
  }
  std::string reason;
  if (message_type(reply.payload) == MessageType::kError) {
    ErrorReply error;
    answer.reason = decode_error(reply.payload, &error, &reason)
                        ? "vehicle sent ERROR " + error.code + ": " + error.text
                        : "protocol error: " + reason;
    return answer;
  }
  if (message_type(reply.payload) != MessageType::kHelm) {
    answer.reason = "protocol error: expected HELM, got " + quote_for_reason(reply.payload);
    return answer;
  }
  if (!decode_helm(reply.payload, &answer.setpoint, &reason)) {
    answer.reason = "protocol error: " + reason;
    return answer;
  }
  if (answer.setpoint.id != request.id) {
    answer.reason = "protocol error: HELM for id " + std::to_string(answer.setpoint.id) +
                    " where id " + std::to_string(request.id) + " was expected";
    drop_session();
    return answer;
  }
  answer.kind = FixKind::kOk;
  return answer;
}

std::optional<int64_t> WireClient::resident_bytes() const {
  if (!link_) return std::nullopt;
  return resident_bytes_of_tree(link_->process_id());
}

EstimatorIdentity WireClient::identity() const {
  // The plugin host's HELLO names the host; the plugin it loaded describes
  // itself in READY as "SPEC (NAME VERSION, in-process)".
  if (peer_identity_.name != "lblcheck-plugin-host") return peer_identity_;
  constexpr std::string_view kTail = ", in-process)";
  const std::string& d = ready_description_;
  const size_t open = d.rfind(" (");
  if (open == std::string::npos || !d.ends_with(kTail)) return {};
  const std::string inner = d.substr(open + 2, d.size() - open - 2 - kTail.size());
  const size_t space = inner.find(' ');
  EstimatorIdentity out{inner.substr(0, space),
                        space == std::string::npos ? "" : inner.substr(space + 1)};
  // InProcessClient::describe's words for a missing name or version.
  if (out.name == "(unnamed)") out.name.clear();
  if (out.version == "(no version)") out.version.clear();
  return out;
}

std::string WireClient::describe() const {
  std::string text = settings_.spec;
  if (!peer_software_.empty()) {
    text += " via " + peer_software_;
  }
  if (!ready_description_.empty()) {
    // A plugin host describes its plugin by the same path: say it once.
    const bool repeats = ready_description_.starts_with(settings_.spec + " ");
    text += repeats ? ready_description_.substr(settings_.spec.size()) : ": " + ready_description_;
  }
  return text;
}

}  // namespace lblcheck::wire
