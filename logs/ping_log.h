// Logs of pings recorded at sea (docs/log-format.md): a CSV with a header
// row, one row per ping: t_s, a reply-time column per beacon, depth_m,
// optional heading_deg and speed_mps, optional truth (x_m,y_m or lat,lon).
// A mission's own pings.csv reads as such a log too.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.h"
#include "scenarios/scenario.h"

namespace lblcheck::logs {

struct LoggedPing {
  std::size_t line = 0;  // 1-based line of the file
  double t_s = 0.0;
  std::vector<double> twtt_s;  // per scenario beacon, in beacon order; NaN = no reply
  std::optional<double> depth_m;
  std::optional<double> heading_deg, speed_mps;
  std::optional<Eigen::Vector2d> truth_end_m;  // x east, y north (m), from x_m,y_m or lat,lon
};

struct PingLog {
  std::string source;
  bool mission_form = false;               // a `lblcheck mission` pings.csv
  std::string truth_columns;               // "x_m,y_m", "lat,lon", ... or empty
  std::vector<std::string> reply_columns;  // per beacon, the column it was read from
  std::vector<std::string> ignored_columns;
  std::vector<LoggedPing> pings;
};

// Most pings a log may hold (a day of pings every 2 s is 43,200).
inline constexpr std::size_t kMaxLogPings = 1'000'000;

// Parses a log for `scenario`'s beacons. Throws InputError naming
// "source:line", the column and what is wrong: a missing column, a reply
// column for a beacon the scenario does not have, a number that is not one,
// a negative or infinite reply time, time going backwards, lat/lon truth
// without the scenario's origin. Never crashes on any bytes.
PingLog parse_ping_log(std::string_view text, const std::string& source, const Scenario& scenario);

// Reads and parses a log file; InputError naming the path if unreadable.
PingLog load_ping_log(const std::filesystem::path& path, const Scenario& scenario);

}  // namespace lblcheck::logs
