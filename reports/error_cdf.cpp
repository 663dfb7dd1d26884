#include "reports/error_cdf.h"

#include <algorithm>
#include <cmath>

#include "reports/number_format.h"
#include "reports/palette.h"

namespace lblcheck::reports {

LinePlot error_cdf_plot(std::vector<double> errors_m, const HorizontalErrorStats& stats,
                        const std::string& title) {
  std::erase_if(errors_m, [](double e) { return !std::isfinite(e); });
  std::sort(errors_m.begin(), errors_m.end());
  LinePlot plot;
  plot.title = title;
  plot.x_label = "horizontal error (m)";
  plot.y_label = "fraction of fixes within";
  plot.y_min = 0.0;
  plot.y_max = 1.0;
  if (errors_m.empty()) {
    plot.series.push_back({"no fixes", {0.0}, {0.0}, SeriesStyle::kPoints, colour::kGrey});
    return plot;
  }
  // A staircase: the fraction steps up by 1/n at each error. No legend: it
  // would sit on the 95 % line's label; the count goes in the title.
  plot.title += " (" + std::to_string(errors_m.size()) + " fixes)";
  Series cdf{"", {0.0}, {0.0}, SeriesStyle::kLine, colour::kBlue};
  const auto n = static_cast<double>(errors_m.size());
  for (std::size_t i = 0; i < errors_m.size(); ++i) {
    cdf.x.push_back(errors_m[i]);
    cdf.y.push_back(static_cast<double>(i) / n);
    cdf.x.push_back(errors_m[i]);
    cdf.y.push_back(static_cast<double>(i + 1) / n);
  }
  plot.series.push_back(std::move(cdf));
  plot.hlines = {{0.5, "50 %"}, {0.95, "95 %"}};
  if (std::isfinite(stats.median_m) && std::isfinite(stats.p95_m)) {
    plot.vlines = {{stats.median_m, "median " + format_significant(stats.median_m, 3) + " m"},
                   {stats.p95_m, "p95 " + format_significant(stats.p95_m, 3) + " m"}};
  }
  plot.x_min = 0.0;
  return plot;
}

}  // namespace lblcheck::reports
