// The cumulative distribution of horizontal errors, the figure navigation
// engineers read CEP and percentile claims from: the fraction of fixes
// within each error, with the median and the 95th percentile marked.
#pragma once

#include <string>
#include <vector>

#include "core/error_stats.h"
#include "reports/plot.h"

namespace lblcheck::reports {

// Non-finite errors are left out; with none left the figure says "no fixes".
// `stats` labels the marks, so they read as summary.json does.
LinePlot error_cdf_plot(std::vector<double> errors_m, const HorizontalErrorStats& stats,
                        const std::string& title);

}  // namespace lblcheck::reports
