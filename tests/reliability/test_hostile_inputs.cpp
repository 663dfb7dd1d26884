// Hostile files and absurd command lines: each is refused with exit 2 and a
// message naming the field or option (never a crash, a hang or a silently
// wrapped value), and the valid neighbour of each is still accepted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/reliability/fault_log.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck::reliability {
namespace {

namespace fs = std::filesystem;
using test_support::run_cli;
using test_support::RunResult;

std::string paper_yaml() {
  std::ifstream in("scenarios/paper.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = test_support::fresh_scratch_dir(name);
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

// Exit 2 with every `parts` in the output.
void expect_refused(const std::string& args, const std::vector<std::string>& parts) {
  const RunResult r = run_cli(args, true);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  for (const std::string& part : parts) {
    EXPECT_NE(r.output.find(part), std::string::npos) << args << ": no '" << part << "' in\n"
                                                      << r.output;
  }
}

TEST(HostileFiles, AMissionWhoseLaneCountOverflowsIsRefusedNotASegfault) {
  tried(Fault::kFile);
  const std::string yaml = replaced(replaced(paper_yaml(), "  x1_m: 90\n", "  x1_m: 1e12\n"),
                                    "  lane_spacing_m: 10\n", "  lane_spacing_m: 0.001\n");
  const fs::path file = write_file("lanes", yaml);
  expect_refused("scenario check " + file.string(), {"mission.lane_spacing_m", "lanes"});
  const fs::path out = test_support::fresh_scratch_dir("lanes_out");
  expect_refused("mission --scenario " + file.string() + " -o " + out.string(),
                 {"lane_spacing_m", "lanes"});
}

TEST(HostileFiles, SeventeenBeaconsAreRefusedNamingTheField) {
  tried(Fault::kFile);
  std::string beacons = "beacons:\n";
  for (int i = 0; i < 17; ++i) {
    beacons += "  - {id: B" + std::to_string(i + 1) + ", x_m: " + std::to_string(i * 5) +
               ", y_m: " + std::to_string((i * 7) % 100) + ", z_m: 10}\n";
  }
  const std::string yaml = replaced(paper_yaml(), "beacons:\n", beacons + "old_beacons:\n");
  // The paper's four beacons follow under a key of their own: drop them.
  std::string text = yaml;
  const size_t from = text.find("old_beacons:\n");
  const size_t to = text.find("\n\n", from);
  text.erase(from, to - from + 1);
  const fs::path file = write_file("beacons17", text);
  expect_refused("scenario check " + file.string(), {"beacons", "17", "16"});
}

TEST(HostileFiles, AScenarioOverTheSizeCapIsRefusedBeforeItIsParsed) {
  tried(Fault::kFile);
  std::string text = paper_yaml() + "\n# padding\n";
  text.append(5u << 20, '#');
  const fs::path file = write_file("huge", text);
  expect_refused("scenario check " + file.string(), {"too large", "4 MiB"});
}

TEST(HostileCommandLines, AbsurdNumbersAreRefusedNamingTheOption) {
  tried(Fault::kFile, 5);
  const std::string out = test_support::fresh_scratch_dir("absurd").string();
  expect_refused("mission --step-s 1e-7 -o " + out, {"step_s", "0.001"});
  expect_refused("mission --seed -1 -o " + out, {"--seed", "whole number"});
  expect_refused("sweep --spacing-m 0x10 -o " + out, {"--spacing-m", "0x10"});
  expect_refused(
      "arrivals --scenario paper --source 10,10,10 --receiver 50,50,10 "
      "--max-bounces -1",
      {"--max-bounces"});
  expect_refused("frobnicate", {"unknown subcommand 'frobnicate'", "sweep"});
  // Their sane neighbours still run.
  EXPECT_EQ(run_cli("arrivals --scenario paper --source 10,10,10 --receiver 50,50,10 "
                    "--max-bounces 0")
                .exit_code,
            0);
}

}  // namespace
}  // namespace lblcheck::reliability
