// Latency order statistics and the resident-memory growth rate.
//
// Growth per fix is a least-squares slope of resident bytes against fixes,
// made robust to one-off events: the samples are cut into kWindows
// consecutive windows, each window gets its own slope, and the rate is the
// median of the window slopes. A leak grows memory in every window; a single
// allocation (a cache filled once, a large scratch buffer, a spike freed
// again) lands in one window and moves the median little or not at all.
// Within a window, samples of different process series (a restart after a
// crash) are centred on their own series' means, so a restart's drop is
// not read as negative growth, nor a fresh process's start-up as a leak.
#include "transport/resource_meter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace lblcheck {
namespace {

constexpr size_t kWindows = 4;
constexpr size_t kMinSamplesPerWindow = 3;

using Sample = ResourceMeter::RssSample;

// Pooled within-series least-squares slope of samples[first, last); NaN when
// no series in the range spans two different fix counts.
double pooled_slope(const std::vector<Sample>& samples, size_t first, size_t last) {
  std::map<int, std::pair<double, double>> sums;  // series -> (sum x, sum y)
  std::map<int, int64_t> counts;
  for (size_t i = first; i < last; ++i) {
    auto& [sx, sy] = sums[samples[i].series];
    sx += static_cast<double>(samples[i].fix);
    sy += static_cast<double>(samples[i].bytes);
    ++counts[samples[i].series];
  }
  double sxx = 0.0, sxy = 0.0;
  for (size_t i = first; i < last; ++i) {
    const int s = samples[i].series;
    const double n = static_cast<double>(counts[s]);
    const double dx = static_cast<double>(samples[i].fix) - sums[s].first / n;
    const double dy = static_cast<double>(samples[i].bytes) - sums[s].second / n;
    sxx += dx * dx;
    sxy += dx * dy;
  }
  return sxx > 0.0 ? sxy / sxx : std::numeric_limits<double>::quiet_NaN();
}

double robust_slope(const std::vector<Sample>& samples) {
  const size_t n = samples.size();
  if (n < kWindows * kMinSamplesPerWindow) return pooled_slope(samples, 0, n);
  std::vector<double> slopes;
  for (size_t w = 0; w < kWindows; ++w) {
    const double slope = pooled_slope(samples, w * n / kWindows, (w + 1) * n / kWindows);
    if (std::isfinite(slope)) slopes.push_back(slope);
  }
  if (slopes.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(slopes.begin(), slopes.end());
  const size_t m = slopes.size();
  return m % 2 == 1 ? slopes[m / 2] : 0.5 * (slopes[m / 2 - 1] + slopes[m / 2]);
}

// Fixes spanned by the samples: first to last sample of each series.
int64_t spanned_fixes(const std::vector<Sample>& samples) {
  std::map<int, std::pair<int64_t, int64_t>> range;
  for (const Sample& s : samples) {
    auto [it, fresh] = range.try_emplace(s.series, s.fix, s.fix);
    it->second.first = std::min(it->second.first, s.fix);
    it->second.second = std::max(it->second.second, s.fix);
  }
  int64_t total = 0;
  for (const auto& [series, r] : range) total += r.second - r.first;
  return total;
}

double nearest_rank(const std::vector<double>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<size_t>(std::max(1.0, std::ceil(q * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

std::string bytes_text(double bytes) {
  char text[48];
  const double a = std::fabs(bytes);
  if (a >= 1024.0 * 1024.0)
    std::snprintf(text, sizeof text, "%.1f MiB", bytes / (1024.0 * 1024.0));
  else if (a >= 1024.0)
    std::snprintf(text, sizeof text, "%.1f KiB", bytes / 1024.0);
  else
    std::snprintf(text, sizeof text, "%.0f B", bytes);
  return text;
}

std::string ms_text(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g ms", ms);
  return text;
}

}  // namespace

std::string ResourceLimits::validate() const {
  if (!std::isfinite(fix_deadline_ms) || fix_deadline_ms < 0.0)
    return "fix_deadline_ms: must be >= 0 (0 = no deadline)";
  if (!std::isfinite(leak_threshold_bytes_per_fix) || leak_threshold_bytes_per_fix <= 0.0)
    return "leak_threshold_bytes_per_fix: must be > 0";
  if (leak_min_fixes < 1) return "leak_min_fixes: the leak check needs at least 1 fix";
  if (leak_min_growth_bytes < 0) return "leak_min_growth_bytes: must be >= 0";
  return {};
}

void ResourceMeter::record_fix(double latency_s) {
  ++fixes_;
  if (std::isfinite(latency_s)) latencies_s_.push_back(latency_s);
}

void ResourceMeter::add_rss_sample(int64_t bytes) {
  samples_.push_back({fixes_, bytes, series_});
  next_sample_at_ = fixes_ + kSampleEveryFixes;
}

bool ResourceMeter::leak_evident(const ResourceLimits& limits) const {
  if (samples_.size() == leak_checked_samples_) return leak_evident_;
  leak_checked_samples_ = samples_.size();
  const int64_t spanned = spanned_fixes(samples_);
  const double slope = robust_slope(samples_);
  leak_evident_ =
      fixes_ >= limits.leak_min_fixes && spanned > 0 && std::isfinite(slope) &&
      slope > limits.leak_threshold_bytes_per_fix &&
      slope * static_cast<double>(spanned) > static_cast<double>(limits.leak_min_growth_bytes);
  return leak_evident_;
}

void ResourceMeter::process_restarted() {
  ++series_;
  next_sample_at_ = fixes_ + kWarmupFixes;
}

ResourceSummary summarize_resources(std::span<const ResourceMeter* const> meters,
                                    const ResourceLimits& limits) {
  ResourceSummary s;
  s.fix_deadline_ms = limits.fix_deadline_ms;
  std::vector<double> all;
  double growth = 0.0;
  for (const ResourceMeter* m : meters) {
    s.fixes += m->fixes();
    all.insert(all.end(), m->latencies_s().begin(), m->latencies_s().end());
    const auto& samples = m->rss_samples();
    if (samples.empty()) continue;
    s.rss_measured = true;
    s.rss_start_bytes += samples.front().bytes;
    s.rss_end_bytes += samples.back().bytes;
    const int64_t spanned = spanned_fixes(samples);
    const double slope = robust_slope(samples);
    if (spanned > 0 && std::isfinite(slope)) {
      s.rss_fixes += spanned;
      growth += slope * static_cast<double>(spanned);
    }
  }
  // Sorted before any statistic: the same latencies give the same figures
  // whatever order the workers recorded them in.
  std::sort(all.begin(), all.end());
  s.timed_fixes = static_cast<int64_t>(all.size());
  if (!all.empty()) {
    s.latency_median_ms = 1e3 * nearest_rank(all, 0.5);
    s.latency_p99_ms = 1e3 * nearest_rank(all, 0.99);
    s.latency_max_ms = 1e3 * all.back();
    if (limits.fix_deadline_ms > 0.0) {
      const double deadline_s = limits.fix_deadline_ms / 1e3;
      s.deadline_misses = all.end() - std::upper_bound(all.begin(), all.end(), deadline_s);
    }
  }
  if (s.rss_fixes > 0) {
    s.rss_growth_bytes = growth;
    s.rss_growth_bytes_per_fix = growth / static_cast<double>(s.rss_fixes);
  }
  if (!s.rss_measured) {
    s.leak_not_judged_why =
        "resident memory is not measurable (the estimator has no process of its own: "
        "in-process or tcp://)";
  } else if (s.fixes < limits.leak_min_fixes) {
    s.leak_not_judged_why = "fewer than " + std::to_string(limits.leak_min_fixes) + " fixes (" +
                            std::to_string(s.fixes) + ")";
  } else if (s.rss_fixes == 0) {
    s.leak_not_judged_why = "too few resident-memory samples";
  } else {
    s.leak_judged = true;
  }
  return s;
}

std::vector<ResourceFailure> judge_resources(const ResourceSummary& s,
                                             const ResourceLimits& limits) {
  std::vector<ResourceFailure> out;
  if (limits.fix_deadline_ms > 0.0 && s.deadline_misses > 0) {
    out.push_back({"DEADLINE_MISS", "resources/DEADLINE_MISS",
                   std::to_string(s.deadline_misses) + " of " + std::to_string(s.timed_fixes) +
                       " fixes took longer than the " + ms_text(limits.fix_deadline_ms) +
                       " deadline (median " + ms_text(s.latency_median_ms) + ", p99 " +
                       ms_text(s.latency_p99_ms) + ", max " + ms_text(s.latency_max_ms) + ")"});
  }
  if (s.leak_judged && s.rss_growth_bytes > static_cast<double>(limits.leak_min_growth_bytes) &&
      s.rss_growth_bytes_per_fix > limits.leak_threshold_bytes_per_fix) {
    out.push_back({"LEAK", "resources/LEAK",
                   "resident memory grew " + bytes_text(s.rss_growth_bytes_per_fix) +
                       " per fix over " + std::to_string(s.rss_fixes) + " fixes (" +
                       bytes_text(s.rss_growth_bytes) + " in all, " +
                       bytes_text(static_cast<double>(s.rss_start_bytes)) + " to " +
                       bytes_text(static_cast<double>(s.rss_end_bytes)) + "); the limit is " +
                       bytes_text(limits.leak_threshold_bytes_per_fix) + " per fix"});
  }
  return out;
}

std::vector<ResourceFigure> resource_figures(const ResourceSummary& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto bytes = [&](int64_t b) { return s.rss_measured ? static_cast<double>(b) : nan; };
  return {
      {"fixes", static_cast<double>(s.fixes), true},
      {"timed_fixes", static_cast<double>(s.timed_fixes), true},
      {"latency_median_ms", s.latency_median_ms, false},
      {"latency_p99_ms", s.latency_p99_ms, false},
      {"latency_max_ms", s.latency_max_ms, false},
      {"fix_deadline_ms", s.fix_deadline_ms > 0.0 ? s.fix_deadline_ms : nan, false},
      {"deadline_misses", static_cast<double>(s.deadline_misses), true},
      {"rss_start_bytes", bytes(s.rss_start_bytes), true},
      {"rss_end_bytes", bytes(s.rss_end_bytes), true},
      {"rss_fixes", s.rss_measured ? static_cast<double>(s.rss_fixes) : nan, true},
      {"rss_growth_bytes", s.rss_growth_bytes, false},
      {"rss_growth_bytes_per_fix", s.rss_growth_bytes_per_fix, false},
  };
}

std::string describe_resources(const ResourceSummary& s) {
  std::string text;
  if (s.timed_fixes == 0) {
    text = "no timed fixes";
  } else {
    text = ms_text(s.latency_median_ms) + " median, " + ms_text(s.latency_p99_ms) + " p99, " +
           ms_text(s.latency_max_ms) + " max over " + std::to_string(s.timed_fixes) + " fixes";
  }
  if (s.fix_deadline_ms > 0.0)
    text += " (" + std::to_string(s.deadline_misses) + " over the " + ms_text(s.fix_deadline_ms) +
            " deadline)";
  if (!s.rss_measured) return text + "; resident memory not measured";
  text += "; resident " + bytes_text(static_cast<double>(s.rss_start_bytes)) + " to " +
          bytes_text(static_cast<double>(s.rss_end_bytes));
  if (std::isfinite(s.rss_growth_bytes_per_fix))
    text += ", growth " + bytes_text(s.rss_growth_bytes_per_fix) + " per fix";
  return text;
}

}  // namespace lblcheck
