// The error statistics as every summary.json gives them: count, median_m,
// p95_m, cep50_m, cep95_m, drms2_m (horizontal, metres; null when there were
// no errors to summarise).
#pragma once

#include <nlohmann/json.hpp>

#include "core/error_stats.h"

namespace lblcheck::reports {

nlohmann::json error_stats_json(const HorizontalErrorStats& s);

// Adds the five statistics (not the count) as keys of `summary`.
void add_error_stats(nlohmann::json& summary, const HorizontalErrorStats& s);

}  // namespace lblcheck::reports
