// The estimator side of the wire protocol: a WireServer answers every
// request exactly once, in order, and answers garbage with ERROR instead of
// crashing or falling out of step.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

#include "core/errors.h"
#include "estimators/builtin_registry.h"
#include "lblcheck/conformance/cases.h"
#include "transport/internal/wire_server.h"
#include "transport/tcp_client.h"
#include "transport/wire_channel.h"
#include "transport/wire_checksum.h"
#include "transport/wire_client.h"
#include "transport/wire_messages.h"

namespace lblcheck::wire {
namespace {

// x = t_s, y = number of beacons configured, z = the "offset" option.
class FakeEstimator final : public EstimatorClient {
 public:
  explicit FakeEstimator(const EstimatorOptions& options) : options_(options) {}
  void configure(const LblConfig& config) override {
    if (config.sound_speed_mps <= 0) {
      throw SetupError("sound speed must be positive");
    }
    num_beacons_ = config.beacons.size();
    timing_sigma_s_ = config.timing_sigma_s;
  }
  void reset() override {}
  FixOutcome fix(const Ping& ping) override {
    FixOutcome out;
    if (ping.t_s < 0) {
      throw std::runtime_error("negative time");
    }
    out.kind = FixKind::kOk;
    const auto it = options_.options.find("offset");
    out.pos_end_m = Vec3(ping.t_s, static_cast<double>(num_beacons_),
                         it == options_.options.end() ? 0.0 : std::stod(it->second));
    out.reason = "seed " + std::to_string(options_.seed);
    // Flags and used beacons that show they travel (version 2 only).
    out.flags = kFlagOutlier;
    out.used_beacons = 0b10;
    if (timing_sigma_s_ > 0) {
      out.reason += " sigma " + std::to_string(timing_sigma_s_);
    }
    return out;
  }
  std::string describe() const override { return "fake"; }
  EstimatorCapabilities capabilities() const override {
    EstimatorCapabilities caps;
    caps.declared = true;
    caps.stateless = true;
    caps.flags = true;
    caps.max_beacons = 4;
    return caps;
  }

 private:
  EstimatorOptions options_;
  size_t num_beacons_ = 0;
  double timing_sigma_s_ = 0.0;
};

class WireServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    int fds[2];
    ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds), 0);
    harness_fd_ = fds[0];
    server_fd_ = fds[1];
    ServerIdentity identity;
    identity.software = "test-server";
    identity.software_version = "9";
    identity.setup_error = setup_error_;
    server_ = std::make_unique<WireServer>(
        [](const EstimatorOptions& o) { return std::make_unique<FakeEstimator>(o); }, identity);
    thread_ = std::thread([this] {
      end_ = server_->serve(server_fd_, server_fd_, true);
      close(server_fd_);
    });
    channel_ = std::make_unique<WireChannel>(harness_fd_, harness_fd_, true);
  }
  void TearDown() override { finish(); }
  // Ends the session from the harness side and returns how the server saw it end.
  SessionEnd finish() {
    if (thread_.joinable()) {
      shutdown(harness_fd_, SHUT_RDWR);
      thread_.join();
      close(harness_fd_);
    }
    return end_;
  }
  void send_raw(const std::string& bytes) {
    ASSERT_EQ(::send(harness_fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(bytes.size()));
  }
  void send(const std::string& payload) { send_raw(seal_line(payload)); }
  // The next reply's payload ("" on timeout or a bad line).
  std::string reply() {
    std::string_view line;
    if (channel_->next_line(Clock::now() + std::chrono::seconds(10), &line) !=
        ChannelEvent::kLine) {
      return "";
    }
    std::string_view payload;
    std::string reason;
    if (!unseal_line(line, &payload, &reason)) {
      return "BAD: " + reason;
    }
    return std::string(payload);
  }
  void handshake_and_configure() {
    send("HELLO 1 1 harness test 0");
    ASSERT_EQ(reply(), "HELLO 1 1 estimator test-server 9");
    send("CONFIG 5 1500 0 2 1");
    send("BEACON 0 A 0 0 10");
    send("BEACON 1 B 100 0 10");
    send("OPTION offset 7.5");
    ASSERT_EQ(reply(), "READY fake");
  }

  std::string setup_error_;
  int harness_fd_ = -1;
  int server_fd_ = -1;
  std::unique_ptr<WireServer> server_;
  std::thread thread_;
  SessionEnd end_ = SessionEnd::kClosed;
  std::unique_ptr<WireChannel> channel_;
};

TEST_F(WireServerTest, AnswersPipelinedPingsInOrderWithOptionsAndSeed) {
  handshake_and_configure();
  for (int i = 0; i < 50; ++i) {
    send("PING " + std::to_string(100 + i) + " " + std::to_string(i) + " - - - - 2 0.1 -");
  }
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(reply(), "FIX " + std::to_string(100 + i) + " OK 1 " + std::to_string(i) +
                           " 2 7.5 0 seed%205");
  }
  send("RESET");
  EXPECT_EQ(reply(), "READY fake");
  send("BYE");
  EXPECT_EQ(reply(), "BYE");
  EXPECT_EQ(finish(), SessionEnd::kBye);
}

// Version 2: CONFIG carries the timing sigma, READY the declared
// capabilities (raw ABI bits and max_beacons), FIX the flags and used beacons.
TEST_F(WireServerTest, Version2CarriesTimingSigmaCapabilitiesAndFlags) {
  send("HELLO 2 1 harness test 0");
  ASSERT_EQ(reply(), "HELLO 2 1 estimator test-server 9");
  send("CONFIG 5 1500 0 2 0 2.5e-05");
  send("BEACON 0 A 0 0 10");
  send("BEACON 1 B 100 0 10");
  // stateless (1) | flags (16) = 17, up to 4 beacons.
  ASSERT_EQ(reply(), "READY fake 17 4");
  send("PING 7 3 - - - - 2 0.1 -");
  EXPECT_EQ(reply(), "FIX 7 OK 1 3 2 0 0 seed%205%20sigma%200.000025 1 2");
  send("RESET");
  EXPECT_EQ(reply(), "READY fake 17 4");
}

// A harness newer than this server is answered with the newest version it
// speaks; a version-1 harness gets version-1 messages only (the v1 tests above).
TEST_F(WireServerTest, ANewerHarnessIsAnsweredWithVersion3) {
  send("HELLO 4 1 harness future 0");
  EXPECT_EQ(reply(), "HELLO 3 1 estimator test-server 9");
}

TEST_F(WireServerTest, GarbageGetsOneErrorEachAndTheStreamStaysInStep) {
  handshake_and_configure();
  send_raw("garbage without checksum\n");
  EXPECT_EQ(reply().rfind("ERROR checksum", 0), 0u);
  send_raw("PING 1 0 - - - - 2 0.1 0.1*00000000\n");
  EXPECT_EQ(reply().rfind("ERROR checksum", 0), 0u);
  send_raw(std::string(10000, 'x') + "\n");
  EXPECT_EQ(reply().rfind("ERROR too-long", 0), 0u);
  send("PING 2 0 - - - - x");
  EXPECT_EQ(reply().rfind("ERROR syntax malformed%20PING", 0), 0u);
  send("NONSENSE 1 2 3");
  EXPECT_EQ(reply().rfind("ERROR syntax", 0), 0u);
  send("PING 3 -1 - - - - 2 0.1 0.1");
  EXPECT_EQ(reply(), "FIX 3 ERROR 0 nan nan nan 0 estimator%20threw:%20negative%20time");
  send("PING 4 2 - - - - 2 0.1 0.1");
  EXPECT_EQ(reply(), "FIX 4 OK 1 2 2 7.5 0 seed%205") << "still in step after the garbage";
}

TEST_F(WireServerTest, PlanAndNavAreAnsweredUnsupportedOnceAndTheStreamStaysInStep) {
  // A plain estimator does not steer: a PLAN group gets one ERROR unsupported
  // after its last WAYPOINT (even a corrupted one), a NAV gets one, and
  // pings go on.
  handshake_and_configure();
  send("PLAN 1.5 3");
  send("WAYPOINT 0 10 10 10");
  send_raw("WAYPOINT 1 10 90 10*00000000\n");
  send("WAYPOINT 2 20 90 10");
  EXPECT_EQ(reply().rfind("ERROR unsupported PLAN%20is%20for%20vehicle%20software", 0), 0u);
  send("NAV 1 0 10 90 1.5");
  EXPECT_EQ(reply().rfind("ERROR unsupported NAV", 0), 0u);
  send("PLAN 1.5 x");
  EXPECT_EQ(reply().rfind("ERROR syntax", 0), 0u);
  send("PING 4 2 - - - - 2 0.1 0.1");
  EXPECT_EQ(reply(), "FIX 4 OK 1 2 2 7.5 0 seed%205") << "still in step";
}

TEST_F(WireServerTest, RequestsBeforeHandshakeOrConfigAreSequenceErrors) {
  send("PING 1 0 - - - - 1 0.1");
  EXPECT_EQ(reply().rfind("ERROR sequence expected%20HELLO", 0), 0u);
  send("HELLO 1 1 harness test 0");
  ASSERT_EQ(reply(), "HELLO 1 1 estimator test-server 9");
  send("PING 1 0 - - - - 1 0.1");
  EXPECT_EQ(reply().rfind("ERROR sequence PING%20before", 0), 0u);
  send("RESET");
  EXPECT_EQ(reply().rfind("ERROR sequence RESET%20before", 0), 0u);
}

TEST_F(WireServerTest, ABadConfigGroupGetsExactlyOneError) {
  send("HELLO 1 1 harness test 0");
  ASSERT_EQ(reply(), "HELLO 1 1 estimator test-server 9");
  send("CONFIG 5 1500 0 2 0");
  send("BEACON 1 A 0 0 10");  // wrong index
  send("BEACON 1 B 100 0 10");
  EXPECT_EQ(reply().rfind("ERROR syntax CONFIG%20rejected:%20BEACON%20index", 0), 0u);
  send("CONFIG 5 -1 0 1 0");
  send("BEACON 0 A 0 0 10");
  EXPECT_EQ(reply(), "ERROR create sound%20speed%20must%20be%20positive");
  send("RESET");
  EXPECT_EQ(reply().rfind("ERROR sequence", 0), 0u) << "a failed CONFIG leaves no estimator";
}

TEST_F(WireServerTest, VersionMismatchIsRefusedNamingBothVersions) {
  send("HELLO 2 7 harness future-lblcheck 9.9");
  const std::string r = reply();
  EXPECT_EQ(r.rfind("ERROR version", 0), 0u) << r;
  EXPECT_NE(r.find("protocol%203%20with%20ABI%201"), std::string::npos) << r;
  EXPECT_NE(r.find("protocol%202%20with%20ABI%207"), std::string::npos) << r;
  EXPECT_EQ(finish(), SessionEnd::kRefused);
}

class WireServerSetupErrorTest : public WireServerTest {
 protected:
  void SetUp() override {
    setup_error_ = "plugin.so: not an lblcheck plugin";
    WireServerTest::SetUp();
  }
};

TEST_F(WireServerSetupErrorTest, HandshakeCarriesTheLoadError) {
  send("HELLO 1 1 harness test 0");
  EXPECT_EQ(reply(), "ERROR setup plugin.so:%20not%20an%20lblcheck%20plugin");
}

}  // namespace
}  // namespace lblcheck::wire

namespace lblcheck::wire {
namespace {

// WireClient and WireServer back to back over a socketpair, no process in
// between: serving an ABI table gives the in-process client's answers.
TEST(WireClientServer, ServedAbiTableMatchesInProcessAndARefusedReconnectIsAnOutcome) {
  int fds[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds), 0);
  WireServer server(abi_table_factory(find_builtin("reference"), "builtin:reference"),
                    ServerIdentity{"test-server", "1", ""});
  std::thread serving([&] {
    server.serve(fds[1], fds[1], true);
    close(fds[1]);
  });
  bool opened = false;
  WireClientSettings settings;
  settings.spec = "socketpair";
  settings.open_link = [&]() -> std::unique_ptr<WireLink> {
    if (opened) {
      throw SetupError("socketpair: cannot reconnect");
    }
    opened = true;
    return std::make_unique<SocketLink>(fds[0], "socketpair peer");
  };
  auto client = std::make_unique<WireClient>(settings);
  EstimatorOptions in_process;
  auto reference = open_estimator("builtin:reference", in_process);
  LblConfig config;
  for (const Vec3& b : {Vec3(0, 0, 10), Vec3(100, 0, 10), Vec3(100, 100, 10), Vec3(0, 100, 10)}) {
    config.beacons.push_back(Beacon{"", b});
  }
  client->configure(config);
  reference->configure(config);
  const Vec3 truth(40, 55, 12);
  const Ping ping = conformance::exact_ping(config, truth);
  const FixOutcome over_wire = client->fix(ping);
  const FixOutcome direct = reference->fix(ping);
  EXPECT_EQ(over_wire.kind, FixKind::kOk) << over_wire.reason;
  EXPECT_EQ(over_wire.pos_end_m, direct.pos_end_m);
  EXPECT_EQ(over_wire.reason, direct.reason);
  EXPECT_EQ(client->describe(), "socketpair via test-server 1: builtin:reference (reference " +
                                    std::string(find_builtin("reference")->version) +
                                    ", in-process)");
  shutdown(fds[1], SHUT_RDWR);  // the peer goes away...
  serving.join();
  const FixOutcome lost = client->fix(ping);
  EXPECT_EQ(lost.kind, FixKind::kCrash) << lost.reason;
  const FixOutcome refused = client->fix(ping);  // ...and cannot be reached again
  EXPECT_EQ(refused.kind, FixKind::kError);
  EXPECT_EQ(refused.reason, "restart failed: socketpair: cannot reconnect");
}

}  // namespace
}  // namespace lblcheck::wire
