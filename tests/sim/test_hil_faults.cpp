// hil-serve against vehicle software that misbehaves: it sends malformed
// fixes, stops answering, sends an overlong line, or commands set-points the
// vehicle cannot obey. Each time the mission ends with a clear reason, the
// pings so far are kept in DIR/pings.csv and summary.json, and the exit code
// is 1. The fake vehicle runs in a thread of this test and speaks the wire
// protocol through the transport library's checksum helpers.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "reports/json_io.h"
#include "tests/sim/hil_test_support.h"
#include "tests/support/scratch_dir.h"
#include "transport/wire_checksum.h"

namespace {

namespace fs = std::filesystem;
using namespace lblcheck::test_support;  // NOLINT(google-build-using-namespace): the HIL helpers

enum class Fault {
  kMalformedFixes,  // after `good_pings`, every FIX has a broken checksum
  kSilent,          // after `good_pings`, reads on but never answers
  kOverlongLine,    // after `good_pings`, one 10,000-byte line, then hangs up
  kNanHeading,      // answers NAV with a NaN heading set-point
};

std::vector<std::string> tokens(const std::string& payload) {
  std::vector<std::string> out;
  std::istringstream in(payload);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

class FakeVehicle {
 public:
  FakeVehicle(Fault fault, int good_pings) : fault_(fault), good_pings_(good_pings) {}

  // Connects to 127.0.0.1:port and serves until the simulator hangs up.
  void run(const std::string& port) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(std::stoi(port)));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return;
    std::string buffer;
    char chunk[4096];
    for (;;) {
      const ssize_t n = recv(fd_, chunk, sizeof chunk, 0);
      if (n <= 0) break;
      buffer.append(chunk, static_cast<size_t>(n));
      size_t nl;
      while ((nl = buffer.find('\n')) != std::string::npos) {
        const std::string line = buffer.substr(0, nl);
        buffer.erase(0, nl + 1);
        std::string_view payload;
        std::string reason;
        if (lblcheck::wire::unseal_line(line, &payload, &reason)) {
          if (!handle(std::string(payload))) {
            close(fd_);
            return;
          }
        }
      }
    }
    close(fd_);
  }

 private:
  void send_line(const std::string& payload) { send_raw(lblcheck::wire::seal_line(payload)); }
  void send_raw(const std::string& bytes) { ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL); }

  // Returns false to hang up.
  bool handle(const std::string& payload) {
    const std::vector<std::string> t = tokens(payload);
    if (t.empty()) return true;
    if (group_left_ > 0) {
      if (--group_left_ == 0) send_line("READY fake-vehicle");
      return true;
    }
    if (t[0] == "HELLO") {
      send_line("HELLO 1 1 estimator fake-vehicle 1");
    } else if (t[0] == "CONFIG" && t.size() == 6) {
      group_left_ = std::stoi(t[4]) + std::stoi(t[5]);
      if (group_left_ == 0) send_line("READY fake-vehicle");
    } else if (t[0] == "PLAN" && t.size() == 3) {
      group_left_ = std::stoi(t[2]);
    } else if (t[0] == "PING") {
      ++pings_;
      if (pings_ <= good_pings_ || fault_ == Fault::kNanHeading) {
        send_line("FIX " + t[1] + " NO_FIX 0 nan nan nan 0 -");
      } else if (fault_ == Fault::kMalformedFixes) {
        send_raw("FIX " + t[1] + " OK 1 50 50 10 0 -*00000000\n");
      } else if (fault_ == Fault::kOverlongLine) {
        send_raw(std::string(10000, 'x') + "\n");
        return false;
      }
      // kSilent: no answer
    } else if (t[0] == "NAV") {
      send_line("HELM " + t[1] + (fault_ == Fault::kNanHeading ? " nan" : " 0") + " 1.5 RUN");
    } else if (t[0] == "BYE") {
      send_line("BYE");
      return false;
    }
    return true;
  }

  Fault fault_;
  int good_pings_;
  int fd_ = -1;
  int group_left_ = 0;
  int pings_ = 0;
};

struct Flight {
  int exit_code = -1;
  int rows = -1;
  nlohmann::json summary;
  std::string log;
};

Flight fly_with(Fault fault, const std::string& name, const std::string& extra_args) {
  const fs::path d = lblcheck::test_support::fresh_scratch_dir("hil_fault_" + name);
  const fs::path log = d.string() + ".log";
  HilServer s = start_hil_server(
      "--accept-timeout-s 20 --fix-timeout-s 0.3 "
      "--reconnect-timeout-s 0.3 " +
          extra_args + " -o " + d.string(),
      log);
  Flight f;
  EXPECT_FALSE(s.port.empty());
  if (s.port.empty()) return f;
  FakeVehicle vehicle(fault, 3);
  std::thread thread([&] { vehicle.run(s.port); });
  f.exit_code = finish_hil_server(s);
  thread.join();
  f.rows = csv_data_rows(d / "pings.csv");
  f.summary = lblcheck::reports::read_json(d / "summary.json");
  f.log = slurp(log);
  return f;
}

TEST(HilFaults, MalformedFixesEndTheMissionAfterThreeInARowWithThePingsKept) {
  const Flight f = fly_with(Fault::kMalformedFixes, "malformed", "");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(f.rows, 6);  // 3 answered, then 3 malformed
  EXPECT_FALSE(f.summary["complete"].get<bool>());
  const std::string why = f.summary["stop_reason"].get<std::string>();
  EXPECT_NE(why.find("3 failed pings in a row"), std::string::npos) << why;
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  EXPECT_NE(f.log.find("stopped early"), std::string::npos) << f.log;
  EXPECT_EQ(f.summary["fix_kinds"]["ERROR"].get<int>(), 3) << f.summary.dump();
}

TEST(HilFaults, AVehicleThatStopsAnsweringEndsTheMissionWithThePingsKept) {
  const Flight f = fly_with(Fault::kSilent, "silent", "");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(f.rows, 6);  // 3 answered, a timeout, then 2 reconnects that nobody took
  const std::string why = f.summary["stop_reason"].get<std::string>();
  EXPECT_NE(why.find("stopped answering"), std::string::npos) << why;
  EXPECT_NE(why.find("no answer within 0.3 s"), std::string::npos) << why;
  EXPECT_NE(why.find("reconnect failed"), std::string::npos) << why;
  EXPECT_EQ(f.summary["fix_kinds"]["TIMEOUT"].get<int>(), 1) << f.summary.dump();
}

TEST(HilFaults, AnOverlongLineIsAProtocolErrorNotACrash) {
  const Flight f = fly_with(Fault::kOverlongLine, "overlong", "");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(f.rows, 6);
  const std::string why = f.summary["stop_reason"].get<std::string>();
  EXPECT_NE(why.find("longer than 4096 bytes"), std::string::npos) << why;
}

TEST(HilFaults, ANanHeadingSetPointIsRefusedAndEndsTheMission) {
  const Flight f = fly_with(Fault::kNanHeading, "nanhelm", "--loop closed");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_FALSE(f.summary["complete"].get<bool>());
  EXPECT_EQ(f.summary["helm_failures"].get<int>(), 3);
  const std::string why = f.summary["stop_reason"].get<std::string>();
  EXPECT_NE(why.find("no usable set-points"), std::string::npos) << why;
  EXPECT_NE(why.find("heading_deg"), std::string::npos) << why;
  EXPECT_EQ(f.rows, 1) << "the helm failed in the first 0.3 s: only the ping at t = 0";
}

}  // namespace
