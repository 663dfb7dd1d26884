#include "logs/log_report.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "reports/csv_writer.h"
#include "reports/error_cdf.h"
#include "reports/error_stats_json.h"
#include "reports/json_io.h"
#include "reports/junit.h"
#include "reports/palette.h"
#include "reports/plot.h"
#include "reports/provenance.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::logs {
namespace {

// The estimator's position when it made a fix.
std::optional<Eigen::Vector2d> estimate_m(const FixOutcome& f) {
  const std::optional<Vec3> p = fix_position(f);
  return p ? std::optional<Eigen::Vector2d>(p->head<2>()) : std::nullopt;
}

std::optional<Eigen::Vector2d> oracle_m(const ScreenedOracle& o) {
  if (!o.fix.usable) {
    return std::nullopt;
  }
  return o.fix.pos_end_m.head<2>();
}

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

// Residual of beacon b in the oracle's fix; NaN when it was not used.
double residual_m(const OracleFix& fix, std::size_t b) {
  for (std::size_t k = 0; k < fix.beacons_used.size(); ++k) {
    if (static_cast<std::size_t>(fix.beacons_used[k]) == b) {
      return fix.residuals_m[k];
    }
  }
  return std::nan("");
}

std::vector<std::string> results_header(const Scenario& s, bool geo) {
  std::vector<std::string> h{"line",        "t_s",       "replies",    "depth_m",
                             "heading_deg", "speed_mps", "est_status", "est_flags",
                             "est_x_m",     "est_y_m",   "est_z_m"};
  if (geo) {
    h.insert(h.end(), {"est_lat_deg", "est_lon_deg"});
  }
  h.insert(h.end(), {"oracle_status", "oracle_class", "oracle_x_m", "oracle_y_m"});
  if (geo) {
    h.insert(h.end(), {"oracle_lat_deg", "oracle_lon_deg"});
  }
  h.insert(h.end(),
           {"oracle_outlier", "oracle_rms_all_m", "est_minus_oracle_m", "truth_x_m", "truth_y_m"});
  if (geo) {
    h.insert(h.end(), {"truth_lat_deg", "truth_lon_deg"});
  }
  h.insert(h.end(), {"est_error_m", "oracle_error_m", "tolerance_m", "verdict", "attribution"});
  for (const Beacon& b : s.beacons) {
    h.push_back("residual_" + b.id + "_m");
  }
  return h;
}

void add_lat_lon(std::vector<reports::CsvField>& row, const std::optional<GeoFrame>& frame,
                 const std::optional<Eigen::Vector2d>& p) {
  if (!frame) {
    return;
  }
  if (!p) {
    row.insert(row.end(), {reports::CsvField::none(), reports::CsvField::none()});
    return;
  }
  const LatLon ll = frame->to_lat_lon(*p);
  row.insert(row.end(), {ll.lat_deg, ll.lon_deg});
}

reports::CsvField opt(const std::optional<double>& v) {
  return v ? reports::CsvField(*v) : reports::CsvField::none();
}

void write_results_csv(const PingLog& log, const Scenario& s, const LogReplayResult& r,
                       const std::filesystem::path& path) {
  const std::optional<GeoFrame> frame =
      s.origin ? std::optional<GeoFrame>(GeoFrame(*s.origin)) : std::nullopt;
  reports::CsvWriter csv(path, results_header(s, frame.has_value()));
  for (const ReplayedLogPing& p : r.pings) {
    const LoggedPing& logged = log.pings[p.log_index];
    const auto est = estimate_m(p.estimate);
    const auto orc = oracle_m(p.oracle);
    const auto nan = reports::CsvField::none();
    std::vector<reports::CsvField> row;
    const long replies = std::count_if(logged.twtt_s.begin(), logged.twtt_s.end(),
                                       [](double t) { return Ping::is_reply(t); });
    row.insert(row.end(), {logged.line, logged.t_s, replies, opt(logged.depth_m),
                           opt(logged.heading_deg), opt(logged.speed_mps),
                           to_string(p.estimate.kind), flags_to_string(p.estimate.flags)});
    if (est) {
      row.insert(row.end(), {est->x(), est->y(), fix_position(p.estimate)->z()});
    } else {
      row.insert(row.end(), {nan, nan, nan});
    }
    add_lat_lon(row, frame, est);
    row.insert(row.end(), {to_string(p.oracle.fix.termination), to_string(p.oracle.fix.geometry)});
    row.insert(row.end(),
               {orc ? reports::CsvField(orc->x()) : nan, orc ? reports::CsvField(orc->y()) : nan});
    add_lat_lon(row, frame, orc);
    row.push_back(p.oracle.outlier_beacon ? s.beacons[*p.oracle.outlier_beacon].id
                  : p.oracle.inconsistent ? std::string("unidentified")
                                          : std::string());
    row.push_back(p.oracle.rms_all_m);
    row.push_back(est && orc ? reports::CsvField((*est - *orc).norm()) : nan);
    const auto& truth = logged.truth_end_m;
    row.insert(row.end(), {truth ? reports::CsvField(truth->x()) : nan,
                           truth ? reports::CsvField(truth->y()) : nan});
    add_lat_lon(row, frame, truth);
    row.push_back(est && truth ? reports::CsvField((*est - *truth).norm()) : nan);
    row.push_back(orc && truth ? reports::CsvField((*orc - *truth).norm()) : nan);
    row.push_back(p.judgement.tolerance_m);
    row.push_back(sweep::to_string(p.judgement.verdict));
    row.push_back(sweep::to_string(p.judgement.attribution));
    for (std::size_t b = 0; b < s.beacons.size(); ++b) {
      row.push_back(residual_m(p.oracle.fix, b));
    }
    csv.row(row);
  }
  csv.commit();
}

// Gaps in the log: an interval between pings over 2.5 times the median one.
nlohmann::json gaps_json(const PingLog& log) {
  std::vector<double> intervals;
  for (std::size_t i = 1; i < log.pings.size(); ++i) {
    intervals.push_back(log.pings[i].t_s - log.pings[i - 1].t_s);
  }
  nlohmann::json out = nlohmann::json::array();
  if (intervals.empty()) {
    return out;
  }
  std::vector<double> sorted = intervals;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median_s = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    if (median_s > 0.0 && intervals[i] > 2.5 * median_s) {
      out.push_back({{"from_t_s", log.pings[i].t_s},
                     {"to_t_s", log.pings[i + 1].t_s},
                     {"duration_s", intervals[i]},
                     {"after_line", log.pings[i].line}});
    }
  }
  return out;
}

void write_trajectory(const PingLog& log, const Scenario& s, const LogReplayResult& r,
                      const std::filesystem::path& path) {
  reports::LinePlot plot;
  plot.title = "replay-log: truth, estimator, oracle";
  plot.x_label = "x east (m)";
  plot.y_label = "y north (m)";
  plot.equal_aspect = true;
  plot.width_px = 900;
  plot.height_px = 850;
  reports::Series truth{"truth", {}, {}, reports::SeriesStyle::kLine, reports::colour::kBlue};
  reports::Series est{"estimator", {}, {}, reports::SeriesStyle::kPoints, reports::colour::kBlack};
  reports::Series orc{"oracle", {}, {}, reports::SeriesStyle::kCrosses, reports::colour::kOrange};
  reports::Series beacons{"beacons", {}, {}, reports::SeriesStyle::kCircles, reports::colour::kRed};
  for (const ReplayedLogPing& p : r.pings) {
    if (const auto& t = log.pings[p.log_index].truth_end_m) {
      truth.x.push_back(t->x());
      truth.y.push_back(t->y());
    }
    if (const auto e = estimate_m(p.estimate)) {
      est.x.push_back(e->x());
      est.y.push_back(e->y());
    }
    if (const auto o = oracle_m(p.oracle)) {
      orc.x.push_back(o->x());
      orc.y.push_back(o->y());
    }
  }
  for (const Beacon& b : s.beacons) {
    beacons.x.push_back(b.pos_end_m.x());
    beacons.y.push_back(b.pos_end_m.y());
  }
  for (reports::Series* series : {&truth, &orc, &est, &beacons}) {
    if (!series->x.empty()) {
      plot.series.push_back(*series);
    }
  }
  reports::render_line_plot(plot, path);
}

// Error over time: against the truth when the log has one, and the
// estimator minus the oracle always.
void write_error_plot(const PingLog& log, const LogReplayResult& r,
                      const std::filesystem::path& path) {
  reports::LinePlot plot;
  plot.title = "replay-log: horizontal error over time";
  plot.x_label = "t (s)";
  plot.y_label = "horizontal error (m)";
  reports::Series est_truth{
      "estimator - truth", {}, {}, reports::SeriesStyle::kPoints, reports::colour::kBlack};
  reports::Series orc_truth{
      "oracle - truth", {}, {}, reports::SeriesStyle::kCrosses, reports::colour::kOrange};
  reports::Series est_orc{
      "estimator - oracle", {}, {}, reports::SeriesStyle::kPoints, reports::colour::kPurple};
  for (const ReplayedLogPing& p : r.pings) {
    const LoggedPing& logged = log.pings[p.log_index];
    const auto e = estimate_m(p.estimate);
    const auto o = oracle_m(p.oracle);
    if (e && logged.truth_end_m) {
      est_truth.x.push_back(logged.t_s);
      est_truth.y.push_back((*e - *logged.truth_end_m).norm());
    }
    if (o && logged.truth_end_m) {
      orc_truth.x.push_back(logged.t_s);
      orc_truth.y.push_back((*o - *logged.truth_end_m).norm());
    }
    if (e && o) {
      est_orc.x.push_back(logged.t_s);
      est_orc.y.push_back((*e - *o).norm());
    }
  }
  for (reports::Series* series : {&est_truth, &orc_truth, &est_orc}) {
    if (!series->x.empty()) {
      plot.series.push_back(*series);
    }
  }
  if (plot.series.empty()) {  // no fix at all: an empty, labelled figure
    plot.series.push_back(
        {"no fixes", {0.0}, {0.0}, reports::SeriesStyle::kPoints, reports::colour::kGrey});
  }
  reports::render_line_plot(plot, path);
}

// The estimator's errors against the truth when the log has it, else
// against the oracle: the distribution CEP claims are read from.
void write_error_cdf(const PingLog& log, const LogReplayResult& r,
                     const std::filesystem::path& path) {
  const LogStats s = log_stats(log, r);
  const bool truth = s.estimator_vs_truth.has_value();
  std::vector<double> errors_m;
  for (const ReplayedLogPing& p : r.pings) {
    const auto e = estimate_m(p.estimate);
    const auto& t = log.pings[p.log_index].truth_end_m;
    const auto reference = truth ? t : oracle_m(p.oracle);
    if (e && reference) errors_m.push_back((*e - *reference).head<2>().norm());
  }
  reports::render_line_plot(
      reports::error_cdf_plot(
          errors_m, truth ? *s.estimator_vs_truth : s.estimator_minus_oracle,
          truth ? "replay-log: estimator - truth" : "replay-log: estimator - oracle"),
      path);
}

void write_junit_file(const PingLog& log, const LogReplayResult& r,
                      const reports::Provenance& provenance, const std::filesystem::path& path) {
  reports::JunitSuite suite;
  suite.name = "replay-log";
  suite.properties = {{"log", log.source}, {"estimator", r.estimator}};
  if (r.create_failure) {
    reports::JunitCase c;
    c.name = "create";
    c.classname = "replay_log.estimator";
    c.outcome = reports::JunitOutcome::kError;
    c.message = *r.create_failure;
    c.type = "ESTIMATOR_DEFECT";
    suite.cases.push_back(c);
  }
  // One case per ping that fails for the estimator's fault, one summary case
  // for the rest, so that a long clean log stays a short file.
  int passed = 0;
  for (const ReplayedLogPing& p : r.pings) {
    if (!p.estimator_failure) {
      ++passed;
      continue;
    }
    const LoggedPing& logged = log.pings[p.log_index];
    reports::JunitCase c;
    c.name = "line " + std::to_string(logged.line) + " t_s " + std::to_string(logged.t_s);
    c.classname = "replay_log.pings";
    c.outcome = p.judgement.verdict == sweep::Verdict::kCrash ||
                        p.judgement.verdict == sweep::Verdict::kTimeout
                    ? reports::JunitOutcome::kError
                    : reports::JunitOutcome::kFailure;
    c.type = sweep::to_string(p.judgement.verdict);
    c.message = std::string(sweep::to_string(p.judgement.verdict)) + " (" +
                to_string(p.estimate.kind) + ") where the oracle fixes; estimator minus oracle " +
                std::to_string(p.judgement.est_err_m) + " m, tolerance " +
                std::to_string(p.judgement.tolerance_m) + " m";
    c.details = p.estimate.reason;
    suite.cases.push_back(c);
  }
  reports::JunitCase rest;
  rest.name = "pings passing";
  rest.classname = "replay_log.pings";
  rest.system_out = std::to_string(passed) + " of " + std::to_string(r.pings.size()) +
                    " pings agree with the oracle or fail for the signal or geometry";
  suite.cases.push_back(rest);
  std::vector<reports::JunitSuite> suites{suite};
  reports::add_provenance_properties(suites, provenance);
  reports::write_junit(path, suites, "lblcheck replay-log");
}

}  // namespace

LogStats log_stats(const PingLog& log, const LogReplayResult& r) {
  LogStats s;
  s.pings = static_cast<int>(r.pings.size());
  std::vector<Eigen::Vector2d> est_orc, est_truth, orc_truth;
  bool any_truth = false;
  for (const ReplayedLogPing& p : r.pings) {
    const auto e = estimate_m(p.estimate);
    const auto o = oracle_m(p.oracle);
    const auto& t = log.pings[p.log_index].truth_end_m;
    any_truth = any_truth || t.has_value();
    s.estimator_fixes += e.has_value();
    s.oracle_fixes += o.has_value();
    s.outlier_pings += p.oracle.outlier_beacon.has_value();
    if (e && o) {
      est_orc.push_back(*e - *o);
    }
    if (e && t) {
      est_truth.push_back(*e - *t);
    }
    if (o && t) {
      orc_truth.push_back(*o - *t);
    }
  }
  s.estimator_failures = r.estimator_failures();
  s.fix_rate = s.pings > 0 ? static_cast<double>(s.estimator_fixes) / s.pings : 0.0;
  s.estimator_minus_oracle = horizontal_error_stats(est_orc);
  if (any_truth) {
    s.estimator_vs_truth = horizontal_error_stats(est_truth);
    s.oracle_vs_truth = horizontal_error_stats(orc_truth);
  }
  return s;
}

nlohmann::json log_summary_json(const PingLog& log, const Scenario& scenario,
                                const LogReplayResult& r, const LogReplayOptions& options) {
  const LogStats s = log_stats(log, r);
  nlohmann::json j;
  j["log"] = log.source;
  j["log_form"] = log.mission_form ? "mission pings.csv" : "log";
  j["scenario"] = scenario.name;
  j["estimator"] = r.estimator;
  j["complete"] = r.complete;
  j["create_failure"] = r.create_failure ? nlohmann::json(*r.create_failure) : nlohmann::json();
  j["pings"] = s.pings;
  j["estimator_fixes"] = s.estimator_fixes;
  j["oracle_fixes"] = s.oracle_fixes;
  j["fix_rate"] = s.fix_rate;
  j["estimator_failures"] = s.estimator_failures;
  j["noise_sigma_s"] = options.tolerance.noise_sigma_s;
  j["tolerance_floor_m"] = options.tolerance.floor_m;
  j["tolerance_k"] = options.tolerance.k_sigma;
  j["outlier_rms_m"] = options.outlier_rms_m(nominal_sound_speed_mps(scenario.water));
  j["columns"] = {{"replies", log.reply_columns},
                  {"truth", log.truth_columns},
                  {"ignored", log.ignored_columns}};
  // Per beacon: the oracle's residuals over the pings it used the reply in,
  // and how often the reply was missing or rejected.
  nlohmann::json beacons = nlohmann::json::array();
  const std::optional<GeoFrame> frame =
      scenario.origin ? std::optional<GeoFrame>(GeoFrame(*scenario.origin)) : std::nullopt;
  for (std::size_t b = 0; b < scenario.beacons.size(); ++b) {
    double sum2 = 0.0, worst = 0.0;
    int used = 0, missing = 0, rejected = 0;
    for (const ReplayedLogPing& p : r.pings) {
      missing += !Ping::is_reply(log.pings[p.log_index].twtt_s[b]);
      rejected += p.oracle.outlier_beacon == b;
      const double res = residual_m(p.oracle.fix, b);
      if (std::isfinite(res)) {
        ++used;
        sum2 += res * res;
        worst = std::max(worst, std::abs(res));
      }
    }
    const Vec3& pos = scenario.beacons[b].pos_end_m;
    nlohmann::json entry = {
        {"id", scenario.beacons[b].id},
        {"x_m", pos.x()},
        {"y_m", pos.y()},
        {"z_m", pos.z()},
        {"replies_missing", missing},
        {"rejected_as_outlier", rejected},
        {"residual_used", used},
        {"residual_rms_m", used > 0 ? number(std::sqrt(sum2 / used)) : nlohmann::json()},
        {"residual_max_abs_m", used > 0 ? number(worst) : nlohmann::json()}};
    if (frame) {
      const LatLon ll = frame->to_lat_lon(pos.head<2>());
      entry["lat_deg"] = ll.lat_deg;
      entry["lon_deg"] = ll.lon_deg;
    }
    beacons.push_back(entry);
  }
  j["beacons"] = beacons;
  if (scenario.origin) {
    j["origin"] = {{"lat_deg", scenario.origin->lat_deg}, {"lon_deg", scenario.origin->lon_deg}};
  }
  j["estimator_minus_oracle"] = reports::error_stats_json(s.estimator_minus_oracle);
  if (s.estimator_vs_truth) {
    j["estimator_vs_truth"] = reports::error_stats_json(*s.estimator_vs_truth);
    j["oracle_vs_truth"] = reports::error_stats_json(*s.oracle_vs_truth);
    // The estimator's error statistics at the top level too, the keys
    // every summary.json gives.
    reports::add_error_stats(j, *s.estimator_vs_truth);
  }
  nlohmann::json outliers = nlohmann::json::array();
  for (const ReplayedLogPing& p : r.pings) {
    if (!p.oracle.outlier_beacon && !p.oracle.inconsistent) {
      continue;
    }
    const LoggedPing& logged = log.pings[p.log_index];
    outliers.push_back(
        {{"line", logged.line},
         {"t_s", logged.t_s},
         {"beacon", p.oracle.outlier_beacon
                        ? nlohmann::json(scenario.beacons[*p.oracle.outlier_beacon].id)
                        : nlohmann::json()},
         {"rms_all_m", p.oracle.rms_all_m},
         {"estimator_status", to_string(p.estimate.kind)},
         {"estimator_flags", flags_to_string(p.estimate.flags)}});
  }
  j["outlier_pings"] = outliers;
  j["gaps"] = gaps_json(log);
  return j;
}

void write_log_report(const PingLog& log, const Scenario& scenario, const LogReplayResult& r,
                      const LogReplayOptions& options, const std::filesystem::path& dir) {
  ensure_directory(dir);
  write_results_csv(log, scenario, r, dir / "results.csv");
  const reports::Provenance provenance = reports::this_run_provenance(
      scenario_fingerprint(scenario), r.estimator_identity.name, r.estimator_identity.version);
  nlohmann::json summary = log_summary_json(log, scenario, r, options);
  summary[reports::kProvenanceKey] = reports::provenance_json(provenance);
  reports::write_json(dir / "summary.json", summary);
  write_trajectory(log, scenario, r, dir / "trajectory.png");
  write_error_plot(log, r, dir / "error.png");
  write_error_cdf(log, r, dir / "error_cdf.png");
  write_junit_file(log, r, provenance, dir / "junit.xml");
}

}  // namespace lblcheck::logs
