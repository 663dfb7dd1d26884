// `lblcheck hil-serve` with the plain-C vehicle client of estimators/examples:
// a full mission over TCP, and a client killed mid-mission (clear error,
// partial pings.csv kept); `lblcheck mission --helm vehicle` with the same
// client started by the harness (exec:) or listening for it (tcp://).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "reports/json_io.h"
#include "tests/sim/hil_test_support.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"
#include "transport/tcp_client.h"

namespace {

namespace fs = std::filesystem;
using namespace lblcheck::test_support;  // NOLINT(google-build-using-namespace): the HIL helpers

TEST(HilServe, ExampleVehicleClientFliesTheMissionOverTcp) {
  const fs::path d = fresh_scratch_dir("hil_full");
  HilServer s = start_hil_server("--max-duration-s 120 --accept-timeout-s 20 -o " + d.string(),
                                 d.string() + ".log");
  ASSERT_FALSE(s.port.empty());
  const std::string client =
      std::string(LBLCHECK_TEST_VEHICLE_CLIENT) + " 127.0.0.1 " + s.port + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(client.c_str())), 0);
  EXPECT_EQ(finish_hil_server(s),
            0);  // every ping fixed (the client's solver is exact on exact times)
  const nlohmann::json j = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_EQ(j["pings"].get<int>(), 61);
  EXPECT_EQ(j["fixes"].get<int>(), 61);
  // The replies are a moving vehicle's; the estimator ignores the motion.
  EXPECT_LT(j["error_max_m"].get<double>(), 0.12);
  EXPECT_EQ(csv_data_rows(d / "pings.csv"), 61);
}

TEST(HilServe, ClientKilledMidMissionKeepsThePartialPingsAndSaysWhy) {
  const fs::path d = fresh_scratch_dir("hil_drop");
  const fs::path log = d.string() + ".log";
  // Realtime, a ping every 2 s; the client is killed after 3 s (2 pings answered).
  HilServer s = start_hil_server(
      "--realtime --max-duration-s 60 --accept-timeout-s 20 -o " + d.string(), log);
  ASSERT_FALSE(s.port.empty());
  const std::string client = "timeout -s KILL 3 " + std::string(LBLCHECK_TEST_VEHICLE_CLIENT) +
                             " 127.0.0.1 " + s.port + " > /dev/null 2>&1";
  std::system(client.c_str());
  EXPECT_EQ(finish_hil_server(s), 1);
  const int rows = csv_data_rows(d / "pings.csv");
  EXPECT_GE(rows, 2);
  EXPECT_LE(rows, 4);
  EXPECT_NE(slurp(log).find("stopped early"), std::string::npos) << slurp(log);
  const nlohmann::json j = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_NE(j["stop_reason"].get<std::string>().find("disconnected"), std::string::npos);
}

// The true (x, y) of every ping in DIR/pings.csv.
std::vector<std::pair<double, double>> true_positions(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::pair<double, double>> out;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      EXPECT_EQ(line.rfind("t_s,true_x_m,true_y_m,fix_valid,fix_x_m,fix_y_m", 0), 0u) << line;
      header = false;
      continue;
    }
    std::stringstream fields(line);
    std::string t, x, y;
    std::getline(fields, t, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    out.emplace_back(std::stod(x), std::stod(y));
  }
  return out;
}

// The closed-loop mission in `closed` was steered by the vehicle software
// (its summary's steered_by holds `steered_by_part`), complete, every ping
// fixed, and along the path of the open-loop mission in `open` ping by ping.
void expect_vehicle_flew_the_open_loop_path(const fs::path& closed, const fs::path& open,
                                            const std::string& steered_by_part) {
  const nlohmann::json c = lblcheck::reports::read_json(closed / "summary.json");
  EXPECT_TRUE(c["complete"].get<bool>());
  EXPECT_EQ(c["loop"], "closed");
  EXPECT_NE(c["steered_by"].get<std::string>().find(steered_by_part), std::string::npos)
      << c["steered_by"];
  EXPECT_EQ(c["helm_failures"].get<int>(), 0);
  EXPECT_EQ(c["pings"], c["fixes"]);
  const auto cp = true_positions(closed / "pings.csv");
  const auto op = true_positions(open / "pings.csv");
  ASSERT_GT(op.size(), 300u);
  // Fixes lag the moving vehicle by the motion the estimator ignores (~7 cm):
  // the closed loop may finish a ping or two apart, and in the turns the lag
  // steers it off the open-loop path by up to about twice as much.
  ASSERT_NEAR(static_cast<double>(cp.size()), static_cast<double>(op.size()), 3.0);
  for (size_t i = 0; i < cp.size(); ++i) {
    EXPECT_LT(lblcheck::test_support::distance_to_path_m(cp[i].first, cp[i].second, op), 0.2)
        << "ping " << i;
  }
}

// Flies the whole paper mission with the plain-C vehicle client; returns hil-serve's exit code.
int fly_example_client(const std::string& loop, const fs::path& dir) {
  fs::remove_all(dir);
  HilServer s = start_hil_server("--loop " + loop + " --accept-timeout-s 20 -o " + dir.string(),
                                 dir.string() + ".log");
  EXPECT_FALSE(s.port.empty());
  const std::string client =
      std::string(LBLCHECK_TEST_VEHICLE_CLIENT) + " 127.0.0.1 " + s.port + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(client.c_str())), 0);
  return finish_hil_server(s);
}

TEST(HilServe, InClosedLoopTheVehicleSoftwareSteersAndFliesThePlan) {
  // The C client takes the plan (PLAN), dead-reckons from NAV and answers
  // HELM set-points with the same line-of-sight guidance as the simulator's:
  // with exact fixes its path must match the open-loop path ping by ping.
  const fs::path closed = fresh_scratch_dir("hil_closed");
  const fs::path open = fresh_scratch_dir("hil_open");
  EXPECT_EQ(fly_example_client("closed", closed), 0) << slurp(closed.string() + ".log");
  EXPECT_EQ(fly_example_client("open", open), 0) << slurp(open.string() + ".log");
  const nlohmann::json o = lblcheck::reports::read_json(open / "summary.json");
  EXPECT_NE(o["steered_by"].get<std::string>().find("simulator"), std::string::npos);
  expect_vehicle_flew_the_open_loop_path(closed, open, "vehicle software (tcp-accept://");
}

TEST(HilServe, AnyPluginFliesOverTcpThroughThePluginHostAndShowsTheCentralHole) {
  const fs::path d = fresh_scratch_dir("hil_host");
  const fs::path log = d.string() + ".log";
  HilServer s = start_hil_server("--accept-timeout-s 20 -o " + d.string(), log);
  ASSERT_FALSE(s.port.empty());
  const std::string host = std::string(LBLCHECK_TEST_PLUGIN_HOST) +
                           " --connect 127.0.0.1:" + s.port +
                           " builtin:paper-like > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(host.c_str())), 0);
  EXPECT_EQ(finish_hil_server(s), 1) << "pings without a fix: exit 1";
  const nlohmann::json j = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_LT(j["fixes"].get<int>(), j["pings"].get<int>());
  ASSERT_EQ(j["missing_fix_intervals"].size(), 1u) << j.dump();
  for (const auto& gap : j["missing_fix_intervals"]) {
    EXPECT_NEAR(gap["start_x_m"].get<double>(), 50.0, 1.0) << gap.dump();
  }
}

TEST(HilServe, ClosedLoopWithSoftwareThatDoesNotSteerIsRefusedWithAWayOut) {
  const fs::path d = fresh_scratch_dir("hil_nohelm");
  const fs::path log = d.string() + ".log";
  HilServer s = start_hil_server("--loop closed --accept-timeout-s 20 -o " + d.string(), log);
  ASSERT_FALSE(s.port.empty());
  const std::string host = std::string(LBLCHECK_TEST_PLUGIN_HOST) +
                           " --connect 127.0.0.1:" + s.port + " builtin:reference > /dev/null 2>&1";
  std::system(host.c_str());
  EXPECT_EQ(finish_hil_server(s), 2);
  const std::string err = slurp(log);
  EXPECT_NE(err.find("refused the mission plan (ERROR unsupported"), std::string::npos) << err;
  EXPECT_NE(err.find("--helm simulator"), std::string::npos) << err;
}

TEST(MissionHelm, VehicleSoftwareStartedByTheHarnessSteersTheClosedLoop) {
  // The same C client as over TCP, started by `lblcheck mission` itself
  // (exec:, stdin/stdout): it takes the plan and steers. With exact times its
  // closed-loop path must match the open-loop path of the simulator's
  // guidance ping by ping (same line-of-sight law, exact fixes).
  const fs::path closed = fresh_scratch_dir("mission_helm_vehicle");
  const fs::path open = fresh_scratch_dir("mission_helm_open");
  const std::string vehicle = std::string("'exec:") + LBLCHECK_TEST_VEHICLE_CLIENT + " --stdio'";
  const RunResult c = run_cli(
      "mission --loop closed --helm vehicle --estimator " + vehicle + " -o " + closed.string(),
      true);
  EXPECT_EQ(c.exit_code, 0) << c.output;
  const RunResult o = run_cli("mission --estimator builtin:reference -o " + open.string(), true);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  expect_vehicle_flew_the_open_loop_path(closed, open, "vehicle software (exec:");
}

TEST(MissionHelm, VehicleSoftwareReachedOverTcpSteersTheClosedLoop) {
  // Vehicle software on "another computer": it listens, lblcheck connects
  // (tcp://). Each accepted socket is served by a fresh C client on its
  // stdin/stdout, as inetd would. The client speaks wire protocol 1 only: it
  // refuses lblcheck's HELLO 2 and closes, lblcheck connects again and offers
  // version 1, so two connections are served (docs/protocol.md, "Versions").
  lblcheck::wire::TcpAcceptor acceptor;
  std::thread vehicle([&acceptor] {
    for (int connection = 0; connection < 2; ++connection) {
      std::unique_ptr<lblcheck::wire::WireLink> link;
      try {
        link = acceptor.accept_link(20.0);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "lblcheck never made connection " << connection + 1 << ": " << e.what();
        return;
      }
      const int fd = link->read_fd();
      fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // the client reads blocking
      posix_spawn_file_actions_t io;
      posix_spawn_file_actions_init(&io);
      posix_spawn_file_actions_adddup2(&io, fd, 0);
      posix_spawn_file_actions_adddup2(&io, fd, 1);
      std::string program = LBLCHECK_TEST_VEHICLE_CLIENT;
      std::string stdio = "--stdio";
      char* argv[] = {program.data(), stdio.data(), nullptr};
      pid_t pid = -1;
      EXPECT_EQ(posix_spawn(&pid, argv[0], &io, nullptr, argv, environ), 0);
      posix_spawn_file_actions_destroy(&io);
      link.reset();  // the client holds the socket now: its exit closes it
      int status = 0;
      if (pid > 0) waitpid(pid, &status, 0);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
          << "vehicle client status " << status << " on connection " << connection + 1;
    }
  });
  const fs::path closed = fresh_scratch_dir("mission_helm_tcp");
  const fs::path open = fresh_scratch_dir("mission_helm_tcp_open");
  const RunResult c = run_cli("mission --loop closed --helm vehicle --estimator tcp://127.0.0.1:" +
                                  std::to_string(acceptor.port()) + " -o " + closed.string(),
                              true);
  vehicle.join();
  EXPECT_EQ(c.exit_code, 0) << c.output;
  const RunResult o = run_cli("mission --estimator builtin:reference -o " + open.string(), true);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  expect_vehicle_flew_the_open_loop_path(closed, open, "vehicle software (tcp://127.0.0.1:");
}

TEST(MissionHelm, AnEstimatorThatCannotSteerIsRefusedBeforeTheFlight) {
  const fs::path d = fresh_scratch_dir("mission_helm_builtin");
  const RunResult r = run_cli(
      "mission --loop closed --helm vehicle --estimator builtin:reference -o " + d.string(), true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot steer"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--helm simulator"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "pings.csv")) << "refused before anything was flown";
  // A plugin behind the plugin host speaks the wire protocol but only makes
  // fixes: it refuses the plan.
  const RunResult host =
      run_cli("mission --loop closed --helm vehicle --estimator " +
                  std::string(LBLCHECK_TEST_EXAMPLE_PLUGIN) + " -o " + d.string(),
              true);
  EXPECT_EQ(host.exit_code, 2) << host.output;
  EXPECT_NE(host.output.find("refused the mission plan (ERROR unsupported"), std::string::npos)
      << host.output;
  // The vehicle steers only in closed loop.
  const RunResult open = run_cli("mission --helm vehicle -o " + d.string(), true);
  EXPECT_EQ(open.exit_code, 2) << open.output;
  EXPECT_NE(open.output.find("only in closed loop"), std::string::npos) << open.output;
  EXPECT_EQ(run_cli("mission --helm nobody -o " + d.string()).exit_code, 2);
}

TEST(HilServe, BadListenAddressExitsTwo) {
  const std::string cmd = std::string(LBLCHECK_CLI) + " hil-serve --listen nonsense -o " +
                          fresh_scratch_dir("hil_bad_listen").string() + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
}

}  // namespace

namespace {

// evo reads TUM lines: "t x y z qx qy qz qw", eight numbers, no header.
std::vector<std::vector<double>> tum_rows(const std::filesystem::path& file) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> row;
    double v = 0;
    while (fields >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

TEST(MissionExport, TumTrajectoriesForEvo) {
  const auto d = lblcheck::test_support::fresh_scratch_dir("mission_tum");
  const auto r = lblcheck::test_support::run_cli(
      "mission --estimator builtin:paper-like --export tum -o " + d.string(), true);
  ASSERT_EQ(r.exit_code, 1) << r.output;  // the paper's hole: pings without a fix
  const auto truth = tum_rows(d / "truth.tum"), estimate = tum_rows(d / "estimate.tum");
  const auto summary = lblcheck::reports::read_json(d / "summary.json");
  EXPECT_EQ(truth.size(), summary["pings"].get<size_t>());
  EXPECT_EQ(estimate.size(), summary["fixes"].get<size_t>());  // the hole has no estimate
  ASSERT_FALSE(estimate.empty());
  for (const auto& row : estimate) {
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(row[7], 1.0);  // identity orientation
  }
  EXPECT_LT(truth.front()[0], truth.back()[0]);  // time increases
  const auto bad =
      lblcheck::test_support::run_cli("mission --export kitti -o " + (d / "bad").string(), true);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

}  // namespace
