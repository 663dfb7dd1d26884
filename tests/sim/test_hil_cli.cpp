// `lblcheck hil-serve` with the plain-C vehicle client of estimators/examples:
// a full mission over TCP, and a client killed mid-mission (clear error,
// partial pings.csv kept).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "reports/json_io.h"

namespace {

namespace fs = std::filesystem;

struct Server {
  FILE* out = nullptr;
  std::string port;
};

// Starts hil-serve on a free port; returns once it printed the port.
Server start_server(const std::string& args, const fs::path& log) {
  Server s;
  const std::string cmd =
      std::string(LBLCHECK_CLI) + " hil-serve --listen 127.0.0.1:0 " + args + " 2> " + log.string();
  s.out = popen(cmd.c_str(), "r");
  char line[512];
  while (s.out && std::fgets(line, sizeof line, s.out)) {
    const std::string l = line;
    const std::string key = "listening on 127.0.0.1:";
    if (const size_t at = l.find(key); at != std::string::npos) {
      s.port = l.substr(at + key.size());
      while (!s.port.empty() && (s.port.back() == '\n' || s.port.back() == '\r')) s.port.pop_back();
      break;
    }
  }
  return s;
}

int finish(Server& s) {
  char line[512];
  while (std::fgets(line, sizeof line, s.out)) {
  }
  return WEXITSTATUS(pclose(s.out));
}

int csv_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') ++rows;
  }
  return rows;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(HilServe, ExampleVehicleClientFliesTheMissionOverTcp) {
  const fs::path d = fs::temp_directory_path() / "lblcheck_test_hil_full";
  fs::remove_all(d);
  Server s = start_server("--max-duration-s 120 --accept-timeout-s 20 -o " + d.string(),
                          fs::temp_directory_path() / "lblcheck_test_hil_full.log");
  ASSERT_FALSE(s.port.empty());
  const std::string client =
      std::string(LBLCHECK_TEST_VEHICLE_CLIENT) + " 127.0.0.1 " + s.port + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(client.c_str())), 0);
  EXPECT_EQ(finish(s), 0);  // every ping fixed (the client's solver is exact on exact times)
  const nlohmann::json j = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_EQ(j["pings"].get<int>(), 61);
  EXPECT_EQ(j["fixes"].get<int>(), 61);
  EXPECT_LT(j["error_max_m"].get<double>(), 0.01);
  EXPECT_EQ(csv_rows(d / "pings.csv"), 61);
}

TEST(HilServe, ClientKilledMidMissionKeepsThePartialPingsAndSaysWhy) {
  const fs::path d = fs::temp_directory_path() / "lblcheck_test_hil_drop";
  const fs::path log = fs::temp_directory_path() / "lblcheck_test_hil_drop.log";
  fs::remove_all(d);
  // Realtime, a ping every 2 s; the client is killed after 3 s (2 pings answered).
  Server s =
      start_server("--realtime --max-duration-s 60 --accept-timeout-s 20 -o " + d.string(), log);
  ASSERT_FALSE(s.port.empty());
  const std::string client = "timeout -s KILL 3 " + std::string(LBLCHECK_TEST_VEHICLE_CLIENT) +
                             " 127.0.0.1 " + s.port + " > /dev/null 2>&1";
  std::system(client.c_str());
  EXPECT_EQ(finish(s), 1);
  const int rows = csv_rows(d / "pings.csv");
  EXPECT_GE(rows, 2);
  EXPECT_LE(rows, 4);
  EXPECT_NE(slurp(log).find("stopped early"), std::string::npos) << slurp(log);
  const nlohmann::json j = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_NE(j["stop_reason"].get<std::string>().find("disconnected"), std::string::npos);
}

TEST(HilServe, BadListenAddressExitsTwo) {
  const std::string cmd =
      std::string(LBLCHECK_CLI) + " hil-serve --listen nonsense -o /tmp/x > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
}

}  // namespace
