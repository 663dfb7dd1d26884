#include "transport/metered_client.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace lblcheck {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool process_replaced(FixKind kind) {
  // The out-of-process clients end a crashed or hung estimator and start a
  // fresh one for the next request.
  return kind == FixKind::kCrash || kind == FixKind::kTimeout || kind == FixKind::kSandboxViolation;
}

}  // namespace

MeteredClient::MeteredClient(std::unique_ptr<EstimatorClient> inner) : inner_(std::move(inner)) {}

void MeteredClient::configure(const LblConfig& config) {
  try {
    inner_->configure(config);
  } catch (const EstimatorSetupFailure& e) {
    if (e.kind() != EstimatorSetupFailure::Kind::kRefused) meter_.process_restarted();
    throw;
  }
}

FixOutcome MeteredClient::fix(const Ping& ping) {
  const auto t0 = Clock::now();
  FixOutcome out = inner_->fix(ping);
  record(out, seconds_since(t0));
  return out;
}

std::vector<FixOutcome> MeteredClient::fix_batch(std::span<const Ping> pings) {
  const auto t0 = Clock::now();
  std::vector<FixOutcome> out = inner_->fix_batch(pings);
  // A client that does not time its fixes: each fix of the batch is charged
  // an equal share of the batch's wall time.
  const double share_s = out.empty() ? 0.0 : seconds_since(t0) / static_cast<double>(out.size());
  for (const FixOutcome& f : out) record(f, share_s);
  return out;
}

class MeteredClient::Late final : public LateFix {
 public:
  Late(std::unique_ptr<LateFix> inner, MeteredClient& meter)
      : inner_(std::move(inner)), meter_(meter) {}
  std::optional<FixOutcome> poll() override {
    std::optional<FixOutcome> out = inner_->poll();
    if (out) record_once(*out);
    return out;
  }
  FixOutcome wait() override {
    FixOutcome out = inner_->wait();
    record_once(out);
    return out;
  }
  bool computing() override { return inner_->computing(); }

 private:
  void record_once(const FixOutcome& outcome) {
    if (recorded_) return;
    recorded_ = true;
    // Its process was replaced when it was set aside: no restart to count.
    const bool timed = !process_replaced(outcome.kind) && std::isfinite(outcome.latency_s);
    meter_.meter_.record_fix(timed ? outcome.latency_s : std::numeric_limits<double>::quiet_NaN());
  }

  std::unique_ptr<LateFix> inner_;
  MeteredClient& meter_;
  bool recorded_ = false;
};

FixAttempt MeteredClient::fix_or_set_aside(const Ping& ping) {
  const auto t0 = Clock::now();
  FixAttempt attempt = inner_->fix_or_set_aside(ping);
  if (!attempt.late) {
    record(attempt.outcome, seconds_since(t0));
    return attempt;
  }
  // The late fix's process was left to it; the next request starts another.
  meter_.process_restarted();
  attempt.late = std::make_unique<Late>(std::move(attempt.late), *this);
  return attempt;
}

void MeteredClient::record(const FixOutcome& outcome, double fallback_latency_s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (process_replaced(outcome.kind)) {
    meter_.record_fix(nan);  // a verdict already; its time is the deadline's
    meter_.process_restarted();
    return;
  }
  meter_.record_fix(std::isfinite(outcome.latency_s) ? outcome.latency_s : fallback_latency_s);
  if (meter_.rss_sample_due()) sample();
}

void MeteredClient::sample() {
  if (const std::optional<int64_t> bytes = inner_->resident_bytes()) meter_.add_rss_sample(*bytes);
}

void MeteredClient::sample_now() {
  // A run shorter than the warm-up gets its one sample here: its resident
  // size is reported, and a lone sample is no growth.
  const auto& samples = meter_.rss_samples();
  if (samples.empty() || samples.back().fix < meter_.fixes() ||
      samples.back().series != meter_.series())
    sample();
}

}  // namespace lblcheck
