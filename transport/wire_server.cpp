#include "transport/internal/wire_server.h"

#include <errno.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "transport/abi_convert.h"
#include "transport/internal/inprocess_client.h"
#include "transport/wire_channel.h"
#include "transport/wire_checksum.h"
#include "transport/wire_messages.h"

namespace lblcheck::wire {

// One harness connection: the handshake state, the estimator of the last
// CONFIG, and the CONFIG group being collected.
class WireServer::Session {
 public:
  Session(const EstimatorFactory& factory, const ServerIdentity& identity, int out_fd,
          bool is_socket)
      : factory_(factory), identity_(identity), out_fd_(out_fd), is_socket_(is_socket) {}

  // Handles one received line; false ends the session.
  bool handle(std::string_view line);
  void handle_too_long() {
    const std::string reason = "message longer than " + std::to_string(kMaxLineBytes) + " bytes";
    if (group_lines_left_ > 0) {
      if (group_error_.empty()) {
        group_error_ = reason;
      }
      if (--group_lines_left_ == 0) {
        finish_config();
      }
    } else {
      reply_error("too-long", reason);
    }
  }
  bool write_failed() const { return write_failed_; }
  SessionEnd end() const { return end_; }

 private:
  bool handle_payload(std::string_view payload);
  void handle_config_line(std::string_view payload);
  void finish_config();
  void reply_unsupported(const char* message);
  bool handle_hello(std::string_view payload);
  void handle_ping(std::string_view payload);

  void reply(const std::string& payload);
  // READY naming the estimator, with what it declared in version 2.
  void reply_ready() {
    ReadyReply ready;
    ready.description = estimator_->describe();
    const EstimatorCapabilities declared = estimator_->capabilities();
    ready.capabilities = capability_bits(declared);
    ready.max_beacons = declared_max_beacons(declared);
    encode_ready(ready, &payload_, version_);
    reply(payload_);
  }
  void reply_error(const std::string& code, const std::string& text) {
    encode_error({code, text}, &payload_);
    reply(payload_);
  }

  const EstimatorFactory& factory_;
  const ServerIdentity& identity_;
  int out_fd_;
  bool is_socket_;
  bool greeted_ = false;
  uint32_t version_ = kProtocolVersion;  // agreed at HELLO
  std::unique_ptr<EstimatorClient> estimator_;

  // CONFIG group in progress: the next `group_lines_left_` lines belong to it.
  size_t group_lines_left_ = 0;
  ConfigHeader group_header_;
  LblConfig group_config_;
  EstimatorOptions group_options_;
  std::string group_error_;
  // PLAN group in progress (this server only computes fixes: it reads the
  // group's WAYPOINT lines, then answers once, "unsupported").
  size_t plan_lines_left_ = 0;

  std::string payload_;
  std::string sealed_;
  PingRequest ping_;
  bool write_failed_ = false;
  SessionEnd end_ = SessionEnd::kClosed;
};

void WireServer::Session::reply(const std::string& payload) {
  sealed_.clear();
  append_sealed_line(sealed_, payload);
  size_t done = 0;
  while (done < sealed_.size() && !write_failed_) {
    const ssize_t n =
        is_socket_ ? ::send(out_fd_, sealed_.data() + done, sealed_.size() - done, MSG_NOSIGNAL)
                   : ::write(out_fd_, sealed_.data() + done, sealed_.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (!(n < 0 && errno == EINTR)) {
      write_failed_ = true;  // the harness is gone; the session ends
    }
  }
}

bool WireServer::Session::handle(std::string_view line) {
  std::string_view payload;
  std::string reason;
  if (!unseal_line(line, &payload, &reason)) {
    if (group_lines_left_ > 0) {
      // A corrupted line inside a CONFIG group still counts as one of its lines.
      if (group_error_.empty()) {
        group_error_ = reason;
      }
      if (--group_lines_left_ == 0) {
        finish_config();
      }
    } else if (plan_lines_left_ > 0) {
      if (--plan_lines_left_ == 0) {
        reply_unsupported("PLAN");
      }
    } else {
      reply_error("checksum", reason);
    }
    return !write_failed_;
  }
  return handle_payload(payload) && !write_failed_;
}

bool WireServer::Session::handle_payload(std::string_view payload) {
  if (group_lines_left_ > 0) {
    handle_config_line(payload);
    return true;
  }
  if (plan_lines_left_ > 0) {
    if (--plan_lines_left_ == 0) {
      reply_unsupported("PLAN");
    }
    return true;
  }
  const MessageType type = message_type(payload);
  if (type == MessageType::kHello) {
    return handle_hello(payload);
  }
  if (type == MessageType::kError) {
    return true;  // a harness explaining why it leaves: no reply
  }
  if (!greeted_) {
    reply_error("sequence", "expected HELLO first, got " + quote_for_reason(payload));
    return true;
  }
  switch (type) {
    case MessageType::kPing:
      handle_ping(payload);
      return true;
    case MessageType::kConfig: {
      std::string reason;
      if (!decode_config(payload, &group_header_, &reason)) {
        reply_error("syntax", reason);
        return true;
      }
      group_config_ = LblConfig{};
      group_config_.sound_speed_mps = group_header_.sound_speed_mps;
      group_config_.turnaround_s = group_header_.turnaround_s;
      group_config_.timing_sigma_s = group_header_.timing_sigma_s;
      group_config_.one_way = group_header_.one_way;
      group_config_.beacons.assign(group_header_.num_beacons, Beacon{});
      group_options_ = EstimatorOptions{};
      group_options_.seed = group_header_.seed;
      group_error_.clear();
      group_lines_left_ = group_header_.num_beacons + group_header_.num_options;
      if (group_lines_left_ == 0) {
        finish_config();
      }
      return true;
    }
    case MessageType::kReset:
      if (!estimator_) {
        reply_error("sequence", "RESET before CONFIG");
      } else {
        estimator_->reset();
        reply_ready();
      }
      return true;
    case MessageType::kPlan: {
      PlanHeader plan;
      std::string reason;
      if (!decode_plan(payload, &plan, &reason)) {
        reply_error("syntax", reason);
      } else if (plan.num_waypoints == 0) {
        reply_unsupported("PLAN");
      } else {
        plan_lines_left_ = plan.num_waypoints;
      }
      return true;
    }
    case MessageType::kNav:
      reply_unsupported("NAV");
      return true;
    case MessageType::kBye:
      reply("BYE");
      end_ = SessionEnd::kBye;
      return false;
    default:
      reply_error("syntax", "unexpected message " + quote_for_reason(payload));
      return true;
  }
}

void WireServer::Session::handle_config_line(std::string_view payload) {
  const size_t beacons_done =
      group_header_.num_beacons + group_header_.num_options - group_lines_left_;
  std::string reason;
  if (beacons_done < group_header_.num_beacons) {
    BeaconLine line;
    if (!decode_beacon(payload, &line, &reason)) {
      // reason already names the field
    } else if (line.index != beacons_done) {
      reason = "BEACON index " + std::to_string(line.index) + " where " +
               std::to_string(beacons_done) + " was expected";
    } else {
      group_config_.beacons[line.index] = line.beacon;
    }
  } else {
    OptionLine line;
    if (decode_option(payload, &line, &reason)) {
      group_options_.options[line.key] = line.value;
    }
  }
  if (!reason.empty() && group_error_.empty()) {
    group_error_ = reason;
  }
  if (--group_lines_left_ == 0) {
    finish_config();
  }
}

void WireServer::Session::reply_unsupported(const char* message) {
  reply_error("unsupported", std::string(message) +
                                 " is for vehicle software that steers in closed-loop HIL; " +
                                 identity_.software + " only computes fixes");
}

void WireServer::Session::finish_config() {
  if (!group_error_.empty()) {
    estimator_.reset();
    reply_error("syntax", "CONFIG rejected: " + group_error_);
    return;
  }
  try {
    auto estimator = factory_(group_options_);
    estimator->configure(group_config_);
    estimator_ = std::move(estimator);
    reply_ready();
  } catch (const std::exception& e) {
    estimator_.reset();
    reply_error("create", e.what());
  } catch (...) {
    estimator_.reset();
    reply_error("create", "the estimator threw a non-standard exception");
  }
}

bool WireServer::Session::handle_hello(std::string_view payload) {
  Hello hello;
  std::string reason;
  if (!decode_hello(payload, &hello, &reason)) {
    reply_error("syntax", reason);
    return true;
  }
  // A harness offers its newest version; this side answers with the newest
  // it speaks up to that one (docs/protocol.md, "Versions").
  if (hello.protocol_version < kOldestProtocolVersion ||
      hello.abi_version != LBLCHECK_ABI_VERSION) {
    reply_error("version", "version mismatch: " + identity_.software + " speaks wire protocol " +
                               std::to_string(kProtocolVersion) + " with ABI " +
                               std::to_string(LBLCHECK_ABI_VERSION) + ", " + hello.software +
                               " speaks wire protocol " + std::to_string(hello.protocol_version) +
                               " with ABI " + std::to_string(hello.abi_version));
    end_ = SessionEnd::kRefused;
    return false;
  }
  if (!identity_.setup_error.empty()) {
    reply_error("setup", identity_.setup_error);
    end_ = SessionEnd::kRefused;
    return false;
  }
  greeted_ = true;
  version_ = std::min(hello.protocol_version, kProtocolVersion);
  Hello mine;
  mine.protocol_version = version_;
  mine.role = "estimator";
  mine.software = identity_.software;
  mine.software_version = identity_.software_version;
  encode_hello(mine, &payload_);
  reply(payload_);
  return true;
}

void WireServer::Session::handle_ping(std::string_view payload) {
  std::string reason;
  if (!decode_ping(payload, &ping_, &reason)) {
    reply_error("syntax", reason);
    return;
  }
  if (!estimator_) {
    reply_error("sequence", "PING before a successful CONFIG");
    return;
  }
  FixOutcome outcome;
  try {
    outcome = estimator_->fix(ping_.ping);
  } catch (const std::exception& e) {
    outcome = FixOutcome{};
    outcome.kind = FixKind::kError;
    outcome.reason = std::string("estimator threw: ") + e.what();
  } catch (...) {
    outcome = FixOutcome{};
    outcome.kind = FixKind::kError;
    outcome.reason = "estimator threw a non-standard exception";
  }
  encode_fix(ping_.id, outcome, &payload_, version_);
  reply(payload_);
}

EstimatorFactory abi_table_factory(const lblcheck_estimator_api* api, std::string spec) {
  return [api, spec = std::move(spec)](const EstimatorOptions& options) {
    check_estimator_api(api, spec);
    return std::make_unique<InProcessClient>(api, nullptr, spec, options);
  };
}

WireServer::WireServer(EstimatorFactory factory, ServerIdentity identity)
    : factory_(std::move(factory)), identity_(std::move(identity)) {}

WireServer::~WireServer() = default;

SessionEnd WireServer::serve(int in_fd, int out_fd, bool is_socket) {
  Session session(factory_, identity_, out_fd, is_socket);
  LineBuffer lines;
  char chunk[16384];
  for (;;) {
    std::string_view line;
    for (;;) {
      const LineBuffer::Next next = lines.next_line(&line);
      if (next == LineBuffer::Next::kNeedMore) {
        break;
      }
      if (next == LineBuffer::Next::kTooLong) {
        session.handle_too_long();
        if (session.write_failed()) {
          return SessionEnd::kClosed;
        }
        continue;
      }
      if (!session.handle(line)) {
        return session.write_failed() ? SessionEnd::kClosed : session.end();
      }
    }
    if (idle_timeout_s_ > 0.0) {
      pollfd ready{in_fd, POLLIN, 0};
      const int rc = ::poll(&ready, 1, static_cast<int>(std::ceil(idle_timeout_s_ * 1000.0)));
      if (rc == 0) {
        return SessionEnd::kClosed;  // an idle peer: make room for the next one
      }
      if (rc < 0 && errno == EINTR) {
        continue;
      }
    }
    const ssize_t n = ::read(in_fd, chunk, sizeof chunk);
    if (n > 0) {
      lines.append(chunk, static_cast<size_t>(n));
    } else if (!(n < 0 && errno == EINTR)) {
      return SessionEnd::kClosed;
    }
  }
}

}  // namespace lblcheck::wire
