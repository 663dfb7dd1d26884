// Shared pieces of the out-of-process transport tests: built paths of the
// plugin host, test plugins and examples; a varied set of pings; a plugin
// host listening on a free loopback port (the tcp:// peer); and an exact,
// bitwise comparison of fix outcomes.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/ping.h"
#include "transport/estimator_client.h"
#include "transport/process_client.h"

namespace lblcheck::transport_test {

inline const std::string kPluginHost = LBLCHECK_TEST_PLUGIN_HOST;
inline const std::string kMisbehavingPlugin = LBLCHECK_TEST_MISBEHAVING_PLUGIN;
inline const std::string kExamplePlugin = LBLCHECK_TEST_EXAMPLE_PLUGIN;
inline const std::string kExampleVehicleClient = LBLCHECK_TEST_EXAMPLE_VEHICLE_CLIENT;

// Deadlines generous enough for ASan on a loaded 2-core machine.
EstimatorOptions options_with_timeout(double fix_timeout_s);

// Pings over the paper's square (conformance::standard_config()): exact ones
// inside and outside the square, with and without depth, a dropout, a prior,
// too few replies, a NaN depth, a negative time, a wrong number of times.
std::vector<Ping> varied_pings(const LblConfig& config);

// lblcheck-plugin-host --listen 127.0.0.1:0 SPEC; killed and reaped on destruction.
class ListeningHost {
 public:
  explicit ListeningHost(const std::string& spec);
  uint16_t port() const { return port_; }
  std::string url() const { return "tcp://127.0.0.1:" + std::to_string(port_); }

 private:
  std::unique_ptr<wire::ProcessLink> process_;
  uint16_t port_ = 0;
};

// Equal kinds, validity, reasons, flags, used beacons, and bit-identical
// positions and covariances.
::testing::AssertionResult same_outcome(const FixOutcome& expected, const FixOutcome& actual);

// True when this process has no child left to reap (no zombie, no survivor).
bool no_children_left();

}  // namespace lblcheck::transport_test
