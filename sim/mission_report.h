// The mission's outputs: pings.csv streamed as the mission runs (so a crash
// or disconnect keeps the pings so far), and at the end summary.json (fix
// rate, error statistics, where fixes were missing), trajectory.png (the
// paper's Figures 8 to 10 and 12: true path, fixes, beacons, missing fixes),
// error.png and error_cdf.png.
#pragma once
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error_stats.h"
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
  PingCsvStream(const std::filesystem::path& path, std::size_t beacon_count);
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
  HorizontalErrorStats errors;  // median, p95, CEP50, CEP95, 2DRMS of the same errors
};
MissionStats mission_stats(const std::vector<PingRow>& pings);

// The mission's trajectories in the TUM format (evo): DIR/truth.tum (the true
// position at each ping) and DIR/estimate.tum (each fix), so that
// `evo_ape tum DIR/truth.tum DIR/estimate.tum` compares them.
void write_mission_tum(const MissionResult& result, const std::filesystem::path& dir);

// Line keeping: the largest distance (m) of the true path from the lane being
// flown, away from the turns: more than end_margin_m from a lane end. In
// closed loop it shows the navigation errors; in open loop, a current's offset.
double max_cross_track_m(const MissionResult& result, double end_margin_m);

// The margin that leaves the turns out: the guidance look-ahead plus a
// turning-circle diameter (speed / turn rate x 2), after which a vehicle
// entering a lane has settled on it (25 m for the paper's mission).
double line_keeping_margin_m(const MissionSpec& spec, const MissionOptions& options);

nlohmann::json mission_summary_json(const Scenario& scenario, const MissionOptions& options,
                                    const std::string& estimator, const MissionResult& result);

// The trajectory figure's title, short enough to fit above it:
// "paper-like, table_0.013.csv times, closed loop". The estimator is named by
// what identifies it (a builtin's name, a plugin's file name, an exec:
// command's program name), at most 28 characters; the full spec and the
// table's folder are in pings.csv's comment line and summary.json.
std::string trajectory_title(const MissionOptions& options, const std::string& estimator_label);

// Trajectory figure: the planned path (the waypoints), the true path, the
// fixes, where fixes were missing and the beacons; `title` goes on top.
// Throws InputError if it cannot be written.
void write_trajectory_png(const Scenario& scenario, const MissionResult& result,
                          const std::string& title, const std::filesystem::path& png_path);

// The fixes' horizontal error over the mission (error.png; missing fixes as
// crosses at zero) and its cumulative distribution (error_cdf.png).
void write_error_pngs(const MissionResult& result, const std::string& title,
                      const std::filesystem::path& dir);

}  // namespace lblcheck::sim
