// The vehicle-side C example (estimators/examples/vehicle_tcp_client.c)
// connects to the harness, as a vehicle computer would, and answers the wire
// protocol: its fixes are exact, and bit-identical to the same solver built
// as a C plugin (example_plugin.c) and run in-process.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "tests/transport/transport_test_support.h"
#include "transport/tcp_client.h"

namespace lblcheck::transport_test {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

TEST(VehicleClient, AnswersPingsOverTcpLikeTheCPlugin) {
  auto acceptor = std::make_shared<wire::TcpAcceptor>("127.0.0.1", 0);
  auto vehicle = std::make_unique<wire::ProcessLink>(
      std::vector<std::string>{kExampleVehicleClient, "127.0.0.1",
                               std::to_string(acceptor->port())},
      "vehicle client", false);
  auto client = wire::accept_tcp_estimator(acceptor, options_with_timeout(5.0), 20.0);
  EXPECT_NE(client->describe().find("vehicle-example 1.0"), std::string::npos)
      << client->describe();
  const LblConfig config = standard_config();
  client->configure(config);

  const std::vector<Ping> pings = varied_pings(config);
  const std::vector<FixOutcome> over_tcp = client->fix_batch(pings);
  for (const Vec3& truth : {Vec3(50, 50, 10), Vec3(12.5, 80.25, 7)}) {
    const FixOutcome fix = client->fix(exact_ping(config, truth));
    EXPECT_EQ(fix.kind, FixKind::kOk) << fix.reason;
    EXPECT_LT((position_or_nan(fix) - truth).norm(), 1e-6);
  }
  client->reset();

  EstimatorOptions in_process;
  in_process.in_process = true;
  auto plugin = open_estimator(kExamplePlugin, in_process);
  plugin->configure(config);
  int ok = 0;
  for (size_t i = 0; i < pings.size(); ++i) {
    EXPECT_TRUE(same_outcome(plugin->fix(pings[i]), over_tcp[i])) << "ping " << i;
    ok += over_tcp[i].kind == FixKind::kOk;
  }
  // The five exact pings with a depth reading and the one with a dropout; the
  // example declines pings without a depth and bad reply times.
  EXPECT_EQ(ok, 6);

  client = nullptr;  // BYE: the vehicle client ends on its own
  EXPECT_NE(vehicle->closed_reason().find("exited with status 0"), std::string::npos);
}

TEST(VehicleClient, NoVehicleConnectingIsASetupError) {
  auto acceptor = std::make_shared<wire::TcpAcceptor>("127.0.0.1", 0);
  try {
    wire::accept_tcp_estimator(acceptor, EstimatorOptions{}, 0.2);
    FAIL() << "nobody connected";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("no estimator connected"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lblcheck::transport_test
