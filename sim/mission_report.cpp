#include "sim/mission_report.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reports/error_cdf.h"
#include "reports/error_stats_json.h"
#include "reports/palette.h"
#include "reports/plot.h"
#include "reports/tum_trajectory.h"
#include "sim/internal/lawnmower.h"

namespace lblcheck::sim {

std::vector<std::string> pings_csv_header(std::size_t beacon_count) {
  std::vector<std::string> h{"t_s", "true_x_m", "true_y_m", "fix_valid", "fix_x_m", "fix_y_m"};
  for (std::size_t i = 1; i <= beacon_count; ++i) {
    h.push_back("twtt_" + std::to_string(i) + "_s");
  }
  h.push_back("fix_kind");
  return h;
}

PingCsvStream::PingCsvStream(const std::filesystem::path& path, std::size_t beacon_count)
    : beacon_count_(beacon_count) {
  std::error_code ec;
  std::filesystem::remove(path, ec);  // a mission starts a fresh table
  out_ = std::make_unique<reports::CsvAppender>(path, pings_csv_header(beacon_count), 1);
}

void PingCsvStream::write(const PingRow& row) {
  std::vector<reports::CsvField> f;
  f.emplace_back(row.t_s);
  f.emplace_back(row.true_pos_end_m.x());
  f.emplace_back(row.true_pos_end_m.y());
  const bool has_fix = row.fix.has_position();
  f.emplace_back(has_fix ? 1 : 0);
  f.push_back(has_fix ? reports::CsvField(row.fix.pos_end_m->x()) : reports::CsvField::none());
  f.push_back(has_fix ? reports::CsvField(row.fix.pos_end_m->y()) : reports::CsvField::none());
  for (std::size_t i = 0; i < beacon_count_; ++i) {
    f.emplace_back(i < row.twtt_s.size() ? row.twtt_s[i] : std::nan(""));
  }
  f.emplace_back(to_string(row.fix.kind));
  out_->row(f);
  out_->flush();
}

std::vector<MissingInterval> missing_intervals(const std::vector<PingRow>& pings) {
  std::vector<MissingInterval> out;
  bool open = false;
  for (const PingRow& p : pings) {
    if (p.fix.has_position()) {
      open = false;
      continue;
    }
    if (!open) {
      out.push_back({p.t_s, p.t_s, p.true_pos_end_m, p.true_pos_end_m, 0});
      open = true;
    }
    out.back().t_end_s = p.t_s;
    out.back().end_end_m = p.true_pos_end_m;
    ++out.back().pings;
  }
  return out;
}

MissionStats mission_stats(const std::vector<PingRow>& pings) {
  MissionStats s;
  s.pings = static_cast<int>(pings.size());
  double sum = 0.0, sum2 = 0.0;
  std::vector<Eigen::Vector2d> errors_m;
  for (const PingRow& p : pings) {
    if (!p.fix.has_position()) {
      continue;
    }
    ++s.fixes;
    errors_m.push_back((*p.fix.pos_end_m - p.true_pos_end_m).head<2>());
    const double e = errors_m.back().norm();
    sum += e;
    sum2 += e * e;
    s.error_max_m = std::max(s.error_max_m, e);
  }
  if (s.pings > 0) {
    s.fix_rate = static_cast<double>(s.fixes) / s.pings;
  }
  if (s.fixes > 0) {
    s.error_mean_m = sum / s.fixes;
    s.error_rms_m = std::sqrt(sum2 / s.fixes);
  }
  s.errors = horizontal_error_stats(errors_m);
  return s;
}

void write_mission_tum(const MissionResult& result, const std::filesystem::path& dir) {
  std::vector<reports::TimedPosition> truth, estimate;
  for (const PingRow& p : result.pings) {
    truth.push_back({p.t_s, p.true_pos_end_m});
    if (p.fix.has_position()) estimate.push_back({p.t_s, *p.fix.pos_end_m});
  }
  reports::write_tum(dir / "truth.tum", truth);
  reports::write_tum(dir / "estimate.tum", estimate);
}

double max_cross_track_m(const MissionResult& result, double end_margin_m) {
  double worst_m = 0.0;
  for (const Vec3& p : result.true_path_end_m) {
    if (const std::optional<double> d = cross_track_m(result.waypoints_end_m, p, end_margin_m)) {
      worst_m = std::max(worst_m, *d);
    }
  }
  return worst_m;
}

double line_keeping_margin_m(const MissionSpec& spec, const MissionOptions& options) {
  const double turn_radius_m = spec.speed_mps / (spec.max_turn_rate_dps * std::numbers::pi / 180.0);
  return options.lookahead_m + 2.0 * turn_radius_m;
}

nlohmann::json mission_summary_json(const Scenario& scenario, const MissionOptions& options,
                                    const std::string& estimator, const MissionResult& result) {
  const MissionStats s = mission_stats(result.pings);
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["estimator"] = estimator;
  j["times"] = options.times;
  j["loop"] = options.loop == LoopMode::kClosed ? "closed" : "open";
  j["steered_by"] = result.steered_by;
  j["helm_failures"] = result.helm_failures;
  if (scenario.mission) {
    j["current_mps"] = {scenario.mission->current_east_mps, scenario.mission->current_north_mps};
  }
  j["realtime"] = options.realtime;
  j["complete"] = result.complete;
  if (!result.stop_reason.empty()) {
    j["stop_reason"] = result.stop_reason;
  }
  j["sim_duration_s"] = result.sim_duration_s;
  j["pings"] = s.pings;
  j["fixes"] = s.fixes;
  j["fix_rate"] = s.fix_rate;
  j["error_mean_m"] = s.error_mean_m;
  j["error_rms_m"] = s.error_rms_m;
  j["error_max_m"] = s.error_max_m;
  reports::add_error_stats(j, s.errors);  // the statistics every summary.json gives
  nlohmann::json kinds = nlohmann::json::object();
  for (const PingRow& p : result.pings) {
    kinds[to_string(p.fix.kind)] = kinds.value(to_string(p.fix.kind), 0) + 1;
  }
  j["fix_kinds"] = kinds;
  nlohmann::json gaps = nlohmann::json::array();
  for (const MissingInterval& m : missing_intervals(result.pings)) {
    gaps.push_back({{"t_start_s", m.t_start_s},
                    {"t_end_s", m.t_end_s},
                    {"pings", m.pings},
                    {"start_x_m", m.start_end_m.x()},
                    {"start_y_m", m.start_end_m.y()},
                    {"end_x_m", m.end_end_m.x()},
                    {"end_y_m", m.end_end_m.y()}});
  }
  j["missing_fix_intervals"] = gaps;
  if (scenario.mission) {
    const double margin_m = line_keeping_margin_m(*scenario.mission, options);
    j["max_cross_track_m"] = max_cross_track_m(result, margin_m);
    j["cross_track_end_margin_m"] = margin_m;
  }
  return j;
}

std::string trajectory_title(const MissionOptions& options, const std::string& estimator_label) {
  std::string times = options.times;
  if (times.starts_with("table:")) {
    times = std::filesystem::path(times.substr(6)).filename().string();
  } else if (times.starts_with("arr:") && times.find('=') == std::string::npos) {
    times = "arr:" + std::filesystem::path(times.substr(4)).filename().string();
  }
  constexpr size_t npos = std::string::npos;
  std::string label = estimator_label;
  if (label.starts_with("builtin:")) {
    label = label.substr(8);
  } else if (label.starts_with("exec:")) {
    const std::string command = label.substr(5);
    label = std::filesystem::path(command.substr(0, command.find(' '))).filename().string();
  } else if (const size_t via = label.find(" via "); label.starts_with("hil:") && via != npos) {
    // "hil:tcp-accept://HOST:PORT via SOFTWARE: ESTIMATOR": the estimator's own name
    const size_t colon = label.find(": ", via);
    label = "HIL " + (colon != npos ? label.substr(colon + 2) : label.substr(via + 5));
  } else if (label.ends_with(".so")) {
    label = std::filesystem::path(label).filename().string();
  }
  constexpr std::size_t kMaxLabel = 28;
  if (label.size() > kMaxLabel) {
    label = label.substr(0, kMaxLabel - 3) + "...";
  }
  return label + ", " + times + " times, " +
         (options.loop == LoopMode::kClosed ? "closed" : "open") + " loop";
}

void write_trajectory_png(const Scenario& scenario, const MissionResult& result,
                          const std::string& title, const std::filesystem::path& png_path) {
  reports::LinePlot plot;
  plot.title = title;
  plot.x_label = "x east (m)";
  plot.y_label = "y north (m)";
  plot.equal_aspect = true;
  plot.width_px = 900;
  plot.height_px = 850;
  reports::Series planned{
      "planned path", {}, {}, reports::SeriesStyle::kLine, reports::colour::kGrey};
  for (const Vec3& w : result.waypoints_end_m) {
    planned.x.push_back(w.x());
    planned.y.push_back(w.y());
  }
  reports::Series path{"true path", {}, {}, reports::SeriesStyle::kLine, reports::colour::kBlue};
  for (const Vec3& p : result.true_path_end_m) {
    path.x.push_back(p.x());
    path.y.push_back(p.y());
  }
  reports::Series fixes{"fixes", {}, {}, reports::SeriesStyle::kPoints, reports::colour::kBlack};
  reports::Series missing{
      "no fix", {}, {}, reports::SeriesStyle::kCrosses, reports::colour::kGreen};
  for (const PingRow& p : result.pings) {
    if (p.fix.has_position()) {
      fixes.x.push_back(p.fix.pos_end_m->x());
      fixes.y.push_back(p.fix.pos_end_m->y());
    } else {
      missing.x.push_back(p.true_pos_end_m.x());
      missing.y.push_back(p.true_pos_end_m.y());
    }
  }
  reports::Series beacons{"beacons", {}, {}, reports::SeriesStyle::kCircles, reports::colour::kRed};
  for (const Beacon& b : scenario.beacons) {
    beacons.x.push_back(b.pos_end_m.x());
    beacons.y.push_back(b.pos_end_m.y());
  }
  // Fixed colours, the paper's (Figures 8 to 10 and 12: blue true path,
  // black fixes, red beacons), green crosses for missing fixes and the planned
  // path in grey, under the true one: a series
  // left out (no missing fix) must not shift the others' colours.
  for (reports::Series* s : {&planned, &path, &fixes, &missing, &beacons}) {
    if (!s->x.empty()) {
      plot.series.push_back(*s);
    }
  }
  render_line_plot(plot, png_path);
}

void write_error_pngs(const MissionResult& result, const std::string& title,
                      const std::filesystem::path& dir) {
  reports::LinePlot over_time;
  over_time.title = title + ": horizontal error";
  over_time.x_label = "t (s)";
  over_time.y_label = "horizontal error (m)";
  reports::Series errors{
      "fix - truth", {}, {}, reports::SeriesStyle::kPoints, reports::colour::kBlack};
  reports::Series missing{
      "no fix", {}, {}, reports::SeriesStyle::kCrosses, reports::colour::kGreen};
  std::vector<double> errors_m;
  for (const PingRow& p : result.pings) {
    if (p.fix.has_position()) {
      errors_m.push_back((*p.fix.pos_end_m - p.true_pos_end_m).head<2>().norm());
      errors.x.push_back(p.t_s);
      errors.y.push_back(errors_m.back());
    } else {
      missing.x.push_back(p.t_s);
      missing.y.push_back(0.0);
    }
  }
  for (reports::Series* s : {&errors, &missing})
    if (!s->x.empty()) over_time.series.push_back(*s);
  if (over_time.series.empty())
    over_time.series.push_back(
        {"no pings", {0.0}, {0.0}, reports::SeriesStyle::kPoints, reports::colour::kGrey});
  over_time.y_min = 0.0;
  reports::render_line_plot(over_time, dir / "error.png");
  reports::render_line_plot(reports::error_cdf_plot(errors_m, mission_stats(result.pings).errors,
                                                    title + ": error distribution"),
                            dir / "error_cdf.png");
}

}  // namespace lblcheck::sim
