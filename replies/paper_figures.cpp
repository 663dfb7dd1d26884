#include "replies/paper_figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "replies/direct_path_map.h"
#include "reports/number_format.h"

namespace lblcheck {

reports::Series beacon_marks(const std::vector<Beacon>& beacons) {
  reports::Series marks;
  marks.label = "beacons";
  marks.style = reports::SeriesStyle::kCircles;
  for (const Beacon& b : beacons) {
    marks.x.push_back(b.pos_end_m.x());
    marks.y.push_back(b.pos_end_m.y());
  }
  return marks;
}

std::vector<reports::RefLine> arrival_markers(const Arrivals& arrivals) {
  std::vector<reports::RefLine> lines;
  for (size_t i = 0; i < arrivals.size();) {
    size_t j = i;
    double sum = 0.0, largest = 0.0;
    for (; j < arrivals.size() && arrivals[j].time_s - arrivals[i].time_s < 1e-9; ++j) {
      sum += arrivals[j].amplitude;
      largest = std::max(largest, std::abs(arrivals[j].amplitude));
    }
    const int n = arrivals[i].bounces();
    // Short labels: they are drawn along the lines, side by side.
    std::string label = n == 0 ? "direct" : std::to_string(n) + "b";
    if (j - i > 1) label += std::abs(sum) <= 1e-12 * largest ? " cancels" : " pair";
    lines.push_back({arrivals[i].time_s, label});
    i = j;
  }
  return lines;
}

reports::LinePlot signal_plot(const Scenario& scenario, const Vec3& source_end_m,
                              const Vec3& receiver_end_m, const Arrivals& arrivals,
                              const SampledSignal& signal) {
  const ToneBurst& tone = scenario.signal;
  reports::LinePlot plot;
  const double range_m = (receiver_end_m - source_end_m).norm();
  plot.title = "Received signal, image method (" + scenario.name + "), source-receiver " +
               reports::format_significant(range_m, 4) + " m";
  plot.x_label = "time after emission (s)";
  plot.y_label = "received voltage V (Q R = " +
                 reports::format_significant(tone.source_level * tone.receiver_sensitivity, 4) +
                 ")";
  // No legend for the one series: it would sit on the last arrivals' labels.
  reports::Series v{"", {}, signal.voltage, reports::SeriesStyle::kLine, -1};
  v.x.resize(signal.voltage.size());
  for (size_t k = 0; k < v.x.size(); ++k)
    v.x[k] = signal.t0_s + static_cast<double>(k) * signal.dt_s;
  plot.series.push_back(std::move(v));
  plot.vlines = arrival_markers(arrivals);
  plot.x_min = signal.t0_s;
  plot.x_max = signal.t0_s + static_cast<double>(signal.voltage.size()) * signal.dt_s;
  for (const double level : scenario.trigger_levels) {
    const std::string text = reports::format_significant(level, 4);
    plot.hlines.push_back({level, "trigger +" + text});
    plot.hlines.push_back({-level, "trigger -" + text});
  }
  return plot;
}

SignalStudy study_signal(const Scenario& scenario, const Vec3& source_end_m,
                         const Vec3& receiver_end_m) {
  SignalStudy study;
  study.arrivals =
      image_arrivals(scenario.water, source_end_m, receiver_end_m, scenario.max_bounces);
  const ToneBurst& tone = scenario.signal;
  require_usable_tone(tone, scenario.source);
  if (study.arrivals.empty()) return study;
  const double t0_s = std::max(0.0, study.arrivals.front().time_s - 0.1 * tone.duration_s);
  const double t1_s = study.arrivals.back().time_s + 1.1 * tone.duration_s;
  study.plot = signal_plot(scenario, source_end_m, receiver_end_m, study.arrivals,
                           sample_signal(study.arrivals, tone, t0_s, t1_s));
  study.plot.x_min = t0_s;
  study.plot.x_max = t1_s;
  for (const double level : scenario.trigger_levels)
    study.replies.push_back(detect_trigger(study.arrivals, tone, level));
  return study;
}

namespace {

// Cell-centred extent of a node grid.
void set_extent(reports::Heatmap& heat, const TableGrid& g, double half_x, double half_y) {
  heat.x0 = g.x0_m - half_x;
  heat.x1 = g.x1_m + half_x;
  heat.y0 = g.y0_m - half_y;
  heat.y1 = g.y1_m + half_y;
  heat.nx = g.nx;
  heat.ny = g.ny;
}

}  // namespace

namespace {

// A map over the study's grid for one level and beacon, beacons marked.
reports::Heatmap study_cell_map(const TriggerStudyResult& result, const TriggerStudyCell& cell,
                                const std::vector<Beacon>& beacons, const std::string& what,
                                const std::string& colourbar_label) {
  const TableGrid& g = result.grid;
  reports::Heatmap heat;
  heat.title = what + ", beacon " + cell.beacon_id + ", trigger " +
               reports::format_significant(cell.level, 4) + " V";
  heat.colourbar_label = colourbar_label;
  set_extent(heat, g, 0.5 * g.dx_m(), 0.5 * g.dy_m());
  heat.overlays.push_back(beacon_marks(beacons));
  return heat;
}

}  // namespace

reports::Heatmap trigger_range_error_map(const TriggerStudyResult& result,
                                         const TriggerStudyCell& cell,
                                         const std::vector<Beacon>& beacons) {
  reports::Heatmap heat = study_cell_map(result, cell, beacons, "Range error",
                                         "reply range - true range (m); blank = no reply");
  heat.values = cell.range_error_m;
  heat.v_min = 0.0;
  return heat;
}

reports::Heatmap direct_status_map(const TriggerStudyResult& result, const TriggerStudyCell& cell,
                                   const std::vector<Beacon>& beacons) {
  const TableGrid& g = result.grid;
  reports::Heatmap heat =
      study_cell_map(result, cell, beacons, "Direct path", "what the reply time comes from");
  heat.palette = reports::Palette::kCategorical;
  // In the categorical colour order: green, grey, orange, red.
  for (const DirectStatus s : {DirectStatus::kDirect, DirectStatus::kMissed,
                               DirectStatus::kOutTriggered, DirectStatus::kShadowed})
    heat.category_labels.push_back(direct_status_name(s));
  heat.v_min = 0;
  heat.v_max = static_cast<double>(heat.category_labels.size() - 1);
  heat.values.resize(g.nodes());
  for (std::size_t i = 0; i < g.nodes(); ++i)
    heat.values[i] = static_cast<double>(
        direct_status(result.direct_eigen_ray[cell.beacon][i], cell.replies[i]));
  return heat;
}

reports::Heatmap interp_error_map(const InterpErrorResult& result, const InterpErrorMap& map,
                                  const ReplyTable& table) {
  const TableGrid& fine = result.fine;
  const double c = result.sound_speed_mps;
  reports::Heatmap heat;
  heat.title = "Bilinear interpolation error, beacon " + map.beacon.id;
  heat.colourbar_label = "interpolated - exact range (m)";
  set_extent(heat, fine, 0.5 * (fine.x1_m - fine.x0_m) / (fine.nx - 1),
             0.5 * (fine.y1_m - fine.y0_m) / (fine.ny - 1));
  heat.values.reserve(map.error_s.size());
  for (const double e : map.error_s) heat.values.push_back(e * c);
  heat.overlays.push_back(beacon_marks(table.beacons));
  if (table.model == "exact" && map.max_abs_error_s > 0.0) {
    // Exact tables err upwards only (r is convex); a log scale shows the 1/r fall-off.
    heat.log_scale = true;
    heat.v_max = map.max_abs_error_s * c;
    heat.v_min = *heat.v_max * 1e-4;
  }
  return heat;
}

std::string file_name_part(const std::string& text) {
  std::string out;
  for (const char ch : text)
    out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-') ? ch : '_';
  return out;
}

}  // namespace lblcheck
