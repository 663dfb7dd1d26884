// An EstimatorClient that forwards every call to the client it wraps and
// records each fix in a ResourceMeter: its latency, and every few fixes the
// resident memory of the estimator's process. What is tested (the calls, the
// pings, the outcomes) is unchanged, so fuzz properties and sweep cells run
// through it as through the bare client.
#pragma once

#include <memory>

#include "transport/estimator_client.h"
#include "transport/resource_meter.h"

namespace lblcheck {

class MeteredClient final : public EstimatorClient {
 public:
  explicit MeteredClient(std::unique_ptr<EstimatorClient> inner);

  void configure(const LblConfig& config) override;
  void reset() override { inner_->reset(); }
  FixOutcome fix(const Ping& ping) override;
  std::vector<FixOutcome> fix_batch(std::span<const Ping> pings) override;
  std::string describe() const override { return inner_->describe(); }
  EstimatorIdentity identity() const override { return inner_->identity(); }
  EstimatorCapabilities capabilities() const override { return inner_->capabilities(); }
  std::optional<int64_t> resident_bytes() const override { return inner_->resident_bytes(); }
  // Set-points are not fixes: the helm is the inner client's, unmetered.
  wire::VehicleHelm* steering() override { return inner_->steering(); }

  // A last resident-memory sample, so the run's end is measured too (and a
  // run shorter than the warm-up has its resident size).
  void sample_now();
  const ResourceMeter& meter() const { return meter_; }
  EstimatorClient& inner() { return *inner_; }

 private:
  void record(const FixOutcome& outcome, double fallback_latency_s);
  void sample();

  std::unique_ptr<EstimatorClient> inner_;
  ResourceMeter meter_;
};

}  // namespace lblcheck
