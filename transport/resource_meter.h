// What an estimator costs while it is tested: the wall time of every fix and
// the growth of its process's resident memory, and the two resource verdicts
// judged from them (DEADLINE_MISS, LEAK). Fuzz runs and sweeps meter their
// clients through MeteredClient (metered_client.h) and report the summary.
// Timing is measured, never deterministic: it belongs in summaries, never in
// results that must be identical for any thread count (a sweep's cells.csv).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace lblcheck {

// Limits of the resource verdicts. Options struct: validate() first.
struct ResourceLimits {
  // DEADLINE_MISS when any timed fix takes longer (a vehicle's real-time
  // budget is broken by one late fix, not by a bad average); 0 = no deadline
  // verdict (latency is still measured and reported).
  double fix_deadline_ms = 0.0;
  // LEAK when resident memory grows faster than this per fix...
  double leak_threshold_bytes_per_fix = 1024.0;
  // ...judged only over at least this many fixes, and only when the growth
  // over the run exceeds leak_min_growth_bytes: malloc keeps freed memory in
  // its arenas and grows them in steps, and that is not a leak.
  int64_t leak_min_fixes = 2000;
  int64_t leak_min_growth_bytes = int64_t{4} << 20;  // 4 MiB
  std::string validate() const;                      // empty when valid
};

// Collects one estimator's fixes. Not thread-safe: one meter per client.
class ResourceMeter {
 public:
  // Resident memory is sampled after this many fixes (the baseline: the
  // estimator's first allocations, its caches and the host's own start-up
  // are not growth), then every kSampleEveryFixes fixes.
  static constexpr int64_t kWarmupFixes = 100;
  static constexpr int64_t kSampleEveryFixes = 32;

  // One answered fix. `latency_s` is NaN for a fix that is not timed (a crash
  // or a timeout: they are verdicts already, and their time is the deadline's).
  void record_fix(double latency_s);
  // True when the fix just recorded is due for a resident-memory sample.
  bool rss_sample_due() const { return fixes_ >= next_sample_at_; }
  // A resident-memory sample, taken after the fix just recorded.
  void add_rss_sample(int64_t bytes);
  // The estimator's process was replaced (after a crash or a hang): memory
  // of the new process is a new series, compared only with itself.
  void process_restarted();

  int64_t fixes() const { return fixes_; }
  int series() const { return series_; }
  // True once this meter's samples already give a LEAK verdict, so that a
  // run meant to be long for the leak check can stop (and a leaking
  // estimator grow no further). Recomputed only when a sample was added.
  bool leak_evident(const ResourceLimits& limits) const;
  const std::vector<double>& latencies_s() const { return latencies_s_; }

  struct RssSample {
    int64_t fix = 0;  // fixes recorded when it was taken
    int64_t bytes = 0;
    int series = 0;  // increases at every process restart
  };
  const std::vector<RssSample>& rss_samples() const { return samples_; }

 private:
  int64_t fixes_ = 0;
  int64_t next_sample_at_ = kWarmupFixes;
  int series_ = 0;
  std::vector<double> latencies_s_;
  std::vector<RssSample> samples_;
  mutable size_t leak_checked_samples_ = 0;
  mutable bool leak_evident_ = false;
};

// The resources of a run, over one or more meters (a sweep's workers).
struct ResourceSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int64_t fixes = 0;        // fixes answered (timed or not)
  int64_t timed_fixes = 0;  // fixes in the latency statistics
  // Nearest-rank order statistics of the timed fixes (the value at rank
  // ceil(q n) of the sorted latencies; the median is the lower median).
  double latency_median_ms = kNaN, latency_p99_ms = kNaN, latency_max_ms = kNaN;
  int64_t deadline_misses = 0;  // timed fixes over ResourceLimits::fix_deadline_ms
  double fix_deadline_ms = 0.0;
  // Resident memory of the estimator's process(es); rss_measured false where
  // the estimator has no process of its own (in-process, tcp://).
  bool rss_measured = false;
  int64_t rss_start_bytes = 0, rss_end_bytes = 0;  // first and last sample (summed over workers)
  int64_t rss_fixes = 0;                   // fixes between the first and last sample of each series
  double rss_growth_bytes_per_fix = kNaN;  // robust slope (see resource_meter.cpp)
  double rss_growth_bytes = kNaN;          // rss_growth_bytes_per_fix * rss_fixes
  bool leak_judged = false;                // enough fixes and growth to judge a leak
  std::string leak_not_judged_why;         // why not, when not
};

ResourceSummary summarize_resources(std::span<const ResourceMeter* const> meters,
                                    const ResourceLimits& limits);

// A resource verdict of the run as a whole (it has no ping to reproduce).
struct ResourceFailure {
  std::string verdict;    // DEADLINE_MISS | LEAK
  std::string signature;  // resources/DEADLINE_MISS | resources/LEAK
  std::string detail;     // the figures that broke the limit
};

// Empty when the run is within its limits.
std::vector<ResourceFailure> judge_resources(const ResourceSummary& summary,
                                             const ResourceLimits& limits);

// The summary's figures under the names the reports give them (the
// `resources` object of a fuzz run's and a sweep's summary.json): one list,
// so both reports use the same keys. NaN: not measured.
struct ResourceFigure {
  const char* name;
  double value;
  bool integer;  // a count or a byte figure, written without a fraction
};
std::vector<ResourceFigure> resource_figures(const ResourceSummary& summary);

// "12.3 ms median, 14.0 ms p99, 52.1 ms max over 4000 fixes; resident +1.2 MiB (+310 B/fix)".
std::string describe_resources(const ResourceSummary& summary);

}  // namespace lblcheck
