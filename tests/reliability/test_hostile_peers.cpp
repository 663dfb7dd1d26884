// Hostile TCP peers of lblcheck-plugin-host --listen: an idle connection does
// not hold off other clients, and is closed after --idle-timeout-s; garbage,
// an oversized line and many clients at once are answered or closed while
// the listener keeps serving.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "lblcheck/conformance/cases.h"
#include "tests/reliability/fault_log.h"
#include "tests/transport/transport_test_support.h"
#include "transport/process_client.h"

namespace lblcheck::reliability {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

// lblcheck-plugin-host --listen on a free port with the given idle timeout.
class Listener {
 public:
  explicit Listener(double idle_timeout_s)
      : link_({transport_test::kPluginHost, "--listen", "127.0.0.1:0", "--idle-timeout-s",
               std::to_string(idle_timeout_s), "builtin:reference"},
              "listening host", false) {
    std::string line;
    char c = 0;
    while (::read(link_.read_fd(), &c, 1) == 1 && c != '\n') line += c;
    port_ = static_cast<uint16_t>(std::stoi(line.substr(line.rfind(':') + 1)));
  }
  uint16_t port() const { return port_; }
  std::string url() const { return "tcp://127.0.0.1:" + std::to_string(port_); }

 private:
  wire::ProcessLink link_;
  uint16_t port_ = 0;
};

int connect_raw(uint16_t port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// True when the peer closed `fd` within timeout_s (after any data it sent).
bool closed_within(int fd, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buffer[4096];
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) > 0) {
      const ssize_t n = read(fd, buffer, sizeof buffer);
      if (n <= 0) return true;
    }
  }
  return false;
}

// A tcp:// client is served: one exact fix.
void expect_served(const Listener& listener) {
  auto client = open_estimator(listener.url(), transport_test::options_with_timeout(5.0));
  client->configure(standard_config());
  const FixOutcome f = client->fix(exact_ping(standard_config(), Vec3(30, 60, 10)));
  EXPECT_EQ(f.kind, FixKind::kOk) << f.reason;
}

TEST(HostilePeers, AnIdleConnectionDoesNotHoldOffOthersAndIsClosed) {
  tried(Fault::kPeer);
  const Listener listener(1.0);
  const int idle = connect_raw(listener.port());
  ASSERT_GE(idle, 0);
  const auto t0 = std::chrono::steady_clock::now();
  expect_served(listener);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.9)
      << "served while the idle client was still connected";
  EXPECT_TRUE(closed_within(idle, 5.0)) << "the idle connection was closed after 1 s";
  close(idle);
}

TEST(HostilePeers, GarbageOversizedLinesAndManyClientsLeaveTheListenerServing) {
  const Listener listener(5.0);
  {
    tried(Fault::kPeer);
    const int fd = connect_raw(listener.port());
    const std::string garbage = "\x01\x02 not a protocol line \xff\n";
    ASSERT_EQ(write(fd, garbage.data(), garbage.size()), static_cast<ssize_t>(garbage.size()));
    char buffer[256];
    EXPECT_GT(read(fd, buffer, sizeof buffer), 0) << "an ERROR reply";
    close(fd);
  }
  {
    tried(Fault::kPeer);
    const int fd = connect_raw(listener.port());
    const std::string big(1u << 20, 'A');
    (void)!write(fd, big.data(), big.size());
    close(fd);
  }
  {
    tried(Fault::kPeer, 20);
    std::vector<int> many;
    for (int i = 0; i < 20; ++i) many.push_back(connect_raw(listener.port()));
    for (int fd : many) close(fd);
  }
  expect_served(listener);
}

}  // namespace
}  // namespace lblcheck::reliability
