// A tcp:// peer that misbehaves (garbage, a bad checksum, an oversized or
// truncated message, a wrong id, a disconnect, a hang) gives a clear error
// outcome for the ping concerned; earlier fixes are kept, and the next fix
// reconnects.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <functional>
#include <thread>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "tests/transport/transport_test_support.h"
#include "transport/tcp_client.h"
#include "transport/wire_channel.h"
#include "transport/wire_checksum.h"
#include "transport/wire_messages.h"

namespace lblcheck::transport_test {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

// What the fake peer does with the n-th PING of the run (counted over all
// connections): answer it (FIX with x = n), or misbehave.
struct Script {
  int bad_ping = -1;  // which ping misbehaves
  std::function<void(int fd, uint64_t id)> misbehave;
  bool close_after_misbehaving = false;
  bool refuse_reconnection = false;
};

// A scripted estimator peer on a loopback port, in a thread. It answers
// HELLO and CONFIG properly and PINGs as the script says.
class FakePeer {
 public:
  explicit FakePeer(Script script)
      : script_(std::move(script)),
        acceptor_(std::make_unique<wire::TcpAcceptor>()),
        port_(acceptor_->port()) {
    thread_ = std::thread([this] { run(); });
  }
  ~FakePeer() {
    stop_ = true;
    thread_.join();
  }
  uint16_t port() const { return port_; }
  int connections() const { return connections_; }

 private:
  static void send_line(int fd, const std::string& payload) {
    const std::string line = wire::seal_line(payload);
    ::send(fd, line.data(), line.size(), MSG_NOSIGNAL);
  }
  void run() {
    while (!stop_) {
      std::unique_ptr<wire::WireLink> link;
      try {
        link = acceptor_->accept_link(0.05);
      } catch (const SetupError&) {
        continue;  // nobody yet: check stop_ again
      }
      ++connections_;
      if (connections_ > 1 && script_.refuse_reconnection) {
        acceptor_.reset();  // later connections are refused
        return;
      }
      serve(link->read_fd());
    }
  }
  void serve(int fd) {
    wire::LineBuffer lines;
    char chunk[4096];
    while (!stop_) {
      std::string_view line;
      while (lines.next_line(&line) == wire::LineBuffer::Next::kLine) {
        std::string_view payload;
        std::string reason;
        if (!wire::unseal_line(line, &payload, &reason)) {
          continue;
        }
        switch (wire::message_type(payload)) {
          case wire::MessageType::kHello:
            send_line(fd, "HELLO 1 1 estimator fake-peer 1");
            break;
          case wire::MessageType::kConfig:
          case wire::MessageType::kReset:
            send_line(fd, "READY fake");
            break;
          case wire::MessageType::kPing: {
            wire::PingRequest ping;
            wire::decode_ping(payload, &ping, &reason);
            const int n = pings_++;
            if (n == script_.bad_ping) {
              script_.misbehave(fd, ping.id);
              if (script_.close_after_misbehaving) {
                return;
              }
              break;
            }
            FixOutcome fix;
            fix.kind = FixKind::kOk;
            fix.pos_end_m = Vec3(n, 0, 10);
            std::string out;
            wire::encode_fix(ping.id, fix, &out);
            send_line(fd, out);
            break;
          }
          default:
            break;
        }
      }
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) {
        continue;
      }
      const ssize_t n = ::read(fd, chunk, sizeof chunk);
      if (n <= 0) {
        return;
      }
      lines.append(chunk, static_cast<size_t>(n));
    }
  }

  Script script_;
  std::unique_ptr<wire::TcpAcceptor> acceptor_;
  uint16_t port_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
  int pings_ = 0;
};

std::vector<Ping> six_pings() {
  return std::vector<Ping>(6, exact_ping(standard_config(), Vec3(30, 60, 10)));
}

std::unique_ptr<EstimatorClient> connect(const FakePeer& peer, double timeout_s = 5.0) {
  auto client = open_estimator("tcp://127.0.0.1:" + std::to_string(peer.port()),
                               options_with_timeout(timeout_s));
  client->configure(standard_config());
  return client;
}

// Batch of six pings with ping 2 misbehaving: 0 and 1 kept, 2 is `kind` with
// `reason_part`, 3..5 answered (on the same or a new connection).
void expect_only_ping_2_lost(const std::vector<FixOutcome>& out, FixKind kind,
                             const std::string& reason_part) {
  ASSERT_EQ(out.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    if (i == 2) {
      EXPECT_EQ(out[i].kind, kind) << out[i].reason;
      EXPECT_NE(out[i].reason.find(reason_part), std::string::npos) << out[i].reason;
      continue;
    }
    EXPECT_EQ(out[i].kind, FixKind::kOk) << "ping " << i << ": " << out[i].reason;
  }
  EXPECT_EQ(position_or_nan(out[0]).x(), 0);
  EXPECT_EQ(position_or_nan(out[1]).x(), 1);
}

void send_raw(int fd, const std::string& bytes) {
  ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
}

// A hung estimator: answers nothing until the harness gives up and closes.
void wait_until_closed(int fd) {
  char chunk[4096];
  for (int i = 0; i < 1000; ++i) {  // at most 10 s
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 10) > 0 && ::read(fd, chunk, sizeof chunk) <= 0) {
      return;
    }
  }
}

TEST(TcpFaults, GarbageIsAnErrorAndTheStreamGoesOn) {
  FakePeer peer({2, [](int fd, uint64_t) { send_raw(fd, "\x01\x02garbage\xff\n"); }});
  auto client = connect(peer);
  expect_only_ping_2_lost(client->fix_batch(six_pings()), FixKind::kError,
                          "protocol error: message without a '*XXXXXXXX' checksum");
  EXPECT_EQ(peer.connections(), 1) << "a bad line does not cost the connection";
}

TEST(TcpFaults, BadChecksumIsAnError) {
  FakePeer peer({2, [](int fd, uint64_t id) {
                   send_raw(fd, "FIX " + std::to_string(id) + " OK 1 1 2 3 0 -*00000000\n");
                 }});
  auto client = connect(peer);
  expect_only_ping_2_lost(client->fix_batch(six_pings()), FixKind::kError, "bad checksum");
}

TEST(TcpFaults, OversizedMessageIsAnErrorThenReconnects) {
  FakePeer peer({2, [](int fd, uint64_t) { send_raw(fd, std::string(100000, '7')); }});
  auto client = connect(peer);
  expect_only_ping_2_lost(client->fix_batch(six_pings()), FixKind::kError,
                          "message longer than 4096 bytes");
  EXPECT_EQ(peer.connections(), 2);
}

TEST(TcpFaults, TruncatedMessageIsAnErrorThenReconnects) {
  Script script{
      2, [](int fd, uint64_t id) { send_raw(fd, "FIX " + std::to_string(id) + " OK 1 1.5"); }};
  script.close_after_misbehaving = true;
  FakePeer peer(script);
  auto client = connect(peer);
  expect_only_ping_2_lost(client->fix_batch(six_pings()), FixKind::kError,
                          "truncated message 'FIX ");
  EXPECT_EQ(peer.connections(), 2);
}

TEST(TcpFaults, WrongIdIsAnErrorThenReconnects) {
  FakePeer peer({2, [](int fd, uint64_t id) {
                   std::string out;
                   FixOutcome fix;
                   fix.kind = FixKind::kNoFix;
                   wire::encode_fix(id + 1000, fix, &out);
                   send_raw(fd, wire::seal_line(out));
                 }});
  auto client = connect(peer);
  expect_only_ping_2_lost(client->fix_batch(six_pings()), FixKind::kError, "where id");
}

TEST(TcpFaults, DisconnectMidRunIsACrashThenReconnects) {
  Script script{2, [](int, uint64_t) {}};
  script.close_after_misbehaving = true;
  FakePeer peer(script);
  auto client = connect(peer);
  std::vector<FixOutcome> out;
  for (const Ping& ping : six_pings()) {
    out.push_back(client->fix(ping));
  }
  expect_only_ping_2_lost(out, FixKind::kCrash, "peer disconnected");
}

TEST(TcpFaults, RefusedReconnectionIsAnErrorPerFixNotAnException) {
  Script script{2, [](int, uint64_t) {}};
  script.close_after_misbehaving = true;
  script.refuse_reconnection = true;
  FakePeer peer(script);
  auto client = connect(peer);
  const std::vector<FixOutcome> out = client->fix_batch(six_pings());
  EXPECT_EQ(out[1].kind, FixKind::kOk);
  EXPECT_EQ(out[2].kind, FixKind::kCrash);
  EXPECT_NE(out[2].reason.find("peer disconnected"), std::string::npos) << out[2].reason;
  EXPECT_EQ(out[3].kind, FixKind::kError);
  EXPECT_NE(out[3].reason.find("reconnect failed"), std::string::npos) << out[3].reason;
}

TEST(TcpFaults, HangingPeerIsATimeoutThenReconnects) {
  Script script{2, [](int fd, uint64_t) { wait_until_closed(fd); }};
  script.close_after_misbehaving = true;
  FakePeer peer(script);
  auto client = connect(peer, 0.3);
  expect_only_ping_2_lost(client->fix_batch(six_pings()), FixKind::kTimeout,
                          "no answer within 0.3 s");
  EXPECT_EQ(peer.connections(), 2);
}

// Which failures are the link's is typed (FixOutcome::link), not read from
// the reason text: a garbled answer and an unreachable peer are; an
// estimator's own ERROR, a crash and a timeout are not link statuses.
TEST(TcpFaults, TheLinkStatusSaysWhichFailuresAreTheLinks) {
  {
    FakePeer peer({2, [](int fd, uint64_t) { send_raw(fd, "\x01\x02garbage\xff\n"); }});
    const std::vector<FixOutcome> out = connect(peer)->fix_batch(six_pings());
    EXPECT_EQ(out[2].link, LinkStatus::kGarbled) << out[2].reason;
    EXPECT_TRUE(link_failed(out[2]));
    EXPECT_EQ(out[3].link, LinkStatus::kUp);
    EXPECT_FALSE(link_failed(out[3]));
  }
  {
    Script script{
        2, [](int fd, uint64_t id) { send_raw(fd, "FIX " + std::to_string(id) + " OK 1 1.5"); }};
    script.close_after_misbehaving = true;
    FakePeer peer(script);
    const std::vector<FixOutcome> out = connect(peer)->fix_batch(six_pings());
    EXPECT_EQ(out[2].link, LinkStatus::kGarbled) << out[2].reason;  // truncated
  }
  {
    FakePeer peer({2, [](int fd, uint64_t) {
                     std::string out;
                     wire::encode_error({"internal", "protocol error: my own words"}, &out);
                     send_raw(fd, wire::seal_line(out));
                   }});
    const std::vector<FixOutcome> out = connect(peer)->fix_batch(six_pings());
    EXPECT_EQ(out[2].kind, FixKind::kError) << out[2].reason;
    EXPECT_EQ(out[2].link, LinkStatus::kUp) << "the estimator answered: " << out[2].reason;
    EXPECT_FALSE(link_failed(out[2]));
  }
  {
    Script script{2, [](int, uint64_t) {}};
    script.close_after_misbehaving = true;
    script.refuse_reconnection = true;
    FakePeer peer(script);
    const std::vector<FixOutcome> out = connect(peer)->fix_batch(six_pings());
    EXPECT_EQ(out[2].kind, FixKind::kCrash);
    EXPECT_EQ(out[2].link, LinkStatus::kUp);
    EXPECT_FALSE(link_failed(out[2]));
    EXPECT_EQ(out[3].link, LinkStatus::kUnreachable) << out[3].reason;
    EXPECT_TRUE(link_failed(out[3]));
  }
}

TEST(TcpFaults, ATcpPeerIsOfferedTheHelm) {
  FakePeer peer({-1, [](int, uint64_t) {}});
  EXPECT_NE(connect(peer)->steering(), nullptr);
}

}  // namespace
}  // namespace lblcheck::transport_test
