#include "scale/resource_merge.h"

#include <algorithm>
#include <cmath>

namespace lblcheck::scale {

namespace {
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
double number_from(const nlohmann::json& j) {
  return j.is_null() ? ResourceSummary::kNaN : j.get<double>();
}
// The larger, NaN (not measured) losing to any figure.
double worst(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return std::max(a, b);
}
}  // namespace

nlohmann::json summary_to_json(const ResourceSummary& s) {
  return {{"fixes", s.fixes},
          {"timed_fixes", s.timed_fixes},
          {"latency_median_ms", number(s.latency_median_ms)},
          {"latency_p99_ms", number(s.latency_p99_ms)},
          {"latency_max_ms", number(s.latency_max_ms)},
          {"deadline_misses", s.deadline_misses},
          {"fix_deadline_ms", s.fix_deadline_ms},
          {"rss_measured", s.rss_measured},
          {"rss_start_bytes", s.rss_start_bytes},
          {"rss_end_bytes", s.rss_end_bytes},
          {"rss_fixes", s.rss_fixes},
          {"rss_growth_bytes_per_fix", number(s.rss_growth_bytes_per_fix)},
          {"rss_growth_bytes", number(s.rss_growth_bytes)},
          {"leak_judged", s.leak_judged},
          {"leak_not_judged_why", s.leak_not_judged_why}};
}

ResourceSummary summary_from_json(const nlohmann::json& j) {
  ResourceSummary s;
  s.fixes = j.at("fixes").get<int64_t>();
  s.timed_fixes = j.at("timed_fixes").get<int64_t>();
  s.latency_median_ms = number_from(j.at("latency_median_ms"));
  s.latency_p99_ms = number_from(j.at("latency_p99_ms"));
  s.latency_max_ms = number_from(j.at("latency_max_ms"));
  s.deadline_misses = j.at("deadline_misses").get<int64_t>();
  s.fix_deadline_ms = j.at("fix_deadline_ms").get<double>();
  s.rss_measured = j.at("rss_measured").get<bool>();
  s.rss_start_bytes = j.at("rss_start_bytes").get<int64_t>();
  s.rss_end_bytes = j.at("rss_end_bytes").get<int64_t>();
  s.rss_fixes = j.at("rss_fixes").get<int64_t>();
  s.rss_growth_bytes_per_fix = number_from(j.at("rss_growth_bytes_per_fix"));
  s.rss_growth_bytes = number_from(j.at("rss_growth_bytes"));
  s.leak_judged = j.at("leak_judged").get<bool>();
  s.leak_not_judged_why = j.at("leak_not_judged_why").get<std::string>();
  return s;
}

ResourceSummary combine_resources(const std::vector<ResourceSummary>& shards,
                                  const ResourceLimits& limits) {
  ResourceSummary out;
  out.fix_deadline_ms = limits.fix_deadline_ms;
  for (const ResourceSummary& s : shards) {
    out.fixes += s.fixes;
    out.timed_fixes += s.timed_fixes;
    out.latency_median_ms = worst(out.latency_median_ms, s.latency_median_ms);
    out.latency_p99_ms = worst(out.latency_p99_ms, s.latency_p99_ms);
    out.latency_max_ms = worst(out.latency_max_ms, s.latency_max_ms);
    out.deadline_misses += s.deadline_misses;
    if (s.rss_measured) {
      out.rss_measured = true;
      out.rss_start_bytes = std::max(out.rss_start_bytes, s.rss_start_bytes);
      out.rss_end_bytes = std::max(out.rss_end_bytes, s.rss_end_bytes);
      out.rss_fixes += s.rss_fixes;
    }
    if (s.leak_judged) {
      // The verdict is the worst judged shard's: a leak in one is a leak.
      if (!out.leak_judged || worst(out.rss_growth_bytes_per_fix, s.rss_growth_bytes_per_fix) !=
                                  out.rss_growth_bytes_per_fix) {
        out.rss_growth_bytes_per_fix = s.rss_growth_bytes_per_fix;
        out.rss_growth_bytes = s.rss_growth_bytes;
      }
      out.leak_judged = true;
      out.leak_not_judged_why.clear();
    } else if (!out.leak_judged) {
      out.rss_growth_bytes_per_fix =
          worst(out.rss_growth_bytes_per_fix, s.rss_growth_bytes_per_fix);
      if (out.leak_not_judged_why.empty())
        out.leak_not_judged_why = s.leak_not_judged_why + " (in each shard)";
    }
  }
  return out;
}

}  // namespace lblcheck::scale
