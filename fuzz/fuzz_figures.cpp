#include "fuzz/fuzz_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "core/nan.h"
#include "reports/palette.h"

namespace lblcheck::fuzz {
namespace {

// A stem from zero to `value` at `x`, broken from the next by a NaN.
void add_stem(reports::Series& stems, reports::Series& tops, double x, double value) {
  stems.x.insert(stems.x.end(), {x, x, kNaN});
  stems.y.insert(stems.y.end(), {0.0, value, kNaN});
  tops.x.push_back(x);
  tops.y.push_back(value);
}

}  // namespace

reports::LinePlot failures_per_property_plot(const FuzzOptions& options, const FuzzReport& report) {
  std::map<Property, int> signatures;
  for (const FailureRecord& f : report.failures) ++signatures[f.property];
  reports::LinePlot plot;
  plot.title = "Failures per property";
  plot.x_label = "property (number, as in the table below)";
  plot.y_label = "count";
  reports::Series failed_stems{"", {}, {}, reports::SeriesStyle::kLine, reports::colour::kRed};
  reports::Series failed{
      "failing cases", {}, {}, reports::SeriesStyle::kPoints, reports::colour::kRed};
  reports::Series distinct{
      "distinct signatures", {}, {}, reports::SeriesStyle::kCircles, reports::colour::kBlack};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Property p : options.properties) {
    const double x = static_cast<int>(p);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    const auto it = report.stats.find(p);
    add_stem(failed_stems, failed, x,
             it == report.stats.end() ? 0.0 : static_cast<double>(it->second.failed));
    distinct.x.push_back(x);
    distinct.y.push_back(signatures.count(p) ? signatures[p] : 0);
  }
  if (failed.x.empty()) {
    plot.series.push_back(
        {"no properties run", {0.0}, {0.0}, reports::SeriesStyle::kPoints, reports::colour::kGrey});
    return plot;
  }
  plot.series = {failed_stems, failed, distinct};
  plot.x_min = lo - 0.5;
  plot.x_max = hi + 0.5;
  plot.y_min = 0.0;
  return plot;
}

reports::LinePlot signatures_over_cases_plot(const FuzzReport& report) {
  std::vector<double> found_at;
  for (const FailureRecord& f : report.failures)
    if (!f.from_corpus) found_at.push_back(static_cast<double>(f.case_index));
  std::sort(found_at.begin(), found_at.end());
  reports::LinePlot plot;
  plot.title = "Distinct failure signatures found, against cases run";
  plot.x_label = "cases run";
  plot.y_label = "distinct signatures";
  // A staircase: one step up at each case that found a new signature.
  reports::Series steps{"", {0.0}, {0.0}, reports::SeriesStyle::kLine, reports::colour::kBlue};
  for (std::size_t i = 0; i < found_at.size(); ++i) {
    steps.x.insert(steps.x.end(), {found_at[i], found_at[i]});
    steps.y.insert(steps.y.end(), {static_cast<double>(i), static_cast<double>(i + 1)});
  }
  const double end =
      std::max(static_cast<double>(report.cases), found_at.empty() ? 1.0 : found_at.back());
  steps.x.push_back(end);
  steps.y.push_back(static_cast<double>(found_at.size()));
  plot.series.push_back(std::move(steps));
  plot.x_min = 0.0;
  plot.y_min = 0.0;
  plot.y_max = std::max(1.0, static_cast<double>(found_at.size()) * 1.1);
  return plot;
}

}  // namespace lblcheck::fuzz
