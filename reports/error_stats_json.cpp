#include "reports/error_stats_json.h"

#include <cmath>

namespace lblcheck::reports {
namespace {

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

void add_error_stats(nlohmann::json& summary, const HorizontalErrorStats& s) {
  summary["median_m"] = number(s.median_m);
  summary["p95_m"] = number(s.p95_m);
  summary["cep50_m"] = number(s.cep50_m);
  summary["cep95_m"] = number(s.cep95_m);
  summary["drms2_m"] = number(s.drms2_m);
}

nlohmann::json error_stats_json(const HorizontalErrorStats& s) {
  nlohmann::json j{{"count", s.count}};
  add_error_stats(j, s);
  return j;
}

}  // namespace lblcheck::reports
