// The mission's outputs: pings.csv streamed as the mission runs (so a crash
// or disconnect keeps the pings so far), and at the end summary.json (fix
// rate, error statistics, where fixes were missing) and trajectory.png (the
// paper's Figures 8 to 10 and 12: true path, fixes, beacons, missing fixes).
#pragma once
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/csv_writer.h"
#include "scenarios/scenario.h"
#include "sim/mission_runner.h"

namespace lblcheck::sim {

// t_s,true_x_m,true_y_m,fix_valid,fix_x_m,fix_y_m,twtt_1_s..twtt_N_s,fix_kind
std::vector<std::string> pings_csv_header(std::size_t beacon_count);

// Streams rows to DIR/pings.csv, replacing any earlier file; every row is
// flushed to the OS at once (a mission is slow: a ping every few seconds).
class PingCsvStream {
 public:
  PingCsvStream(const std::filesystem::path& path, std::size_t beacon_count,
                std::vector<std::string> comment_lines);
  void write(const PingRow& row);

 private:
  std::size_t beacon_count_;
  std::unique_ptr<reports::CsvAppender> out_;
};

// A run of consecutive pings without a valid fix.
struct MissingInterval {
  double t_start_s = 0.0, t_end_s = 0.0;
  Vec3 start_end_m = Vec3::Zero(), end_end_m = Vec3::Zero();
  int pings = 0;
};
std::vector<MissingInterval> missing_intervals(const std::vector<PingRow>& pings);

struct MissionStats {
  int pings = 0, fixes = 0;
  double fix_rate = 0.0;
  double error_mean_m = 0.0, error_rms_m = 0.0, error_max_m = 0.0;  // horizontal, valid fixes
};
MissionStats mission_stats(const std::vector<PingRow>& pings);

nlohmann::json mission_summary_json(const Scenario& scenario, const MissionOptions& options,
                                    const std::string& estimator, const MissionResult& result);

// Trajectory figure; `title` goes on top. Throws InputError if it cannot be written.
void write_trajectory_png(const Scenario& scenario, const MissionResult& result,
                          const std::string& title, const std::filesystem::path& png_path);

}  // namespace lblcheck::sim
