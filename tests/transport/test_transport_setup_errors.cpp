// Setup failures of the out-of-process transports are SetupErrors with a
// message that says what is wrong: an ABI version mismatch naming both
// versions, a missing entry symbol, a file that is not a plugin, a missing
// plugin host, a command that does not exist or does not speak the
// protocol, a refused connection.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/errors.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"
#include "tests/transport/transport_test_support.h"
#include "transport/out_of_process.h"
#include "transport/tcp_client.h"
#include "transport/wire_checksum.h"

namespace lblcheck::transport_test {
namespace {

// The SetupError message of opening and configuring `spec`, or "" if none.
std::string setup_error_of(const std::string& spec, const EstimatorOptions& options = {}) {
  try {
    auto client = open_estimator(spec, options);
    LblConfig config;
    config.beacons = {Beacon{"A", Vec3(0, 0, 10)}};
    config.sound_speed_mps = 1500;
    client->configure(config);
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_MESSAGE_HAS(message, part) \
  EXPECT_NE((message).find(part), std::string::npos) << "message: " << (message)

TEST(TransportSetupErrors, AbiVersionMismatchNamesBothVersions) {
  const std::string message = setup_error_of(test_plugins::kAbiVersion2);
  EXPECT_MESSAGE_HAS(message, test_plugins::kAbiVersion2);
  EXPECT_MESSAGE_HAS(message, "ABI 2");
  EXPECT_MESSAGE_HAS(message, "ABI 1");
}

TEST(TransportSetupErrors, MissingEntrySymbolIsNamed) {
  const std::string message = setup_error_of(test_plugins::kAbiNoEntry);
  EXPECT_MESSAGE_HAS(message, "no symbol lblcheck_estimator_entry");
}

TEST(TransportSetupErrors, AFileThatIsNotAPluginIsRefusedByTheHost) {
  const std::string path = test_support::fresh_scratch_dir("not_a_plugin").string() + ".so";
  std::ofstream(path) << "this is text, not a shared library\n";
  const std::string message = setup_error_of(path);
  EXPECT_MESSAGE_HAS(message, "cannot load the plugin");
  std::remove(path.c_str());
}

TEST(TransportSetupErrors, MissingPluginHostSaysWhereToPointIt) {
  setenv("LBLCHECK_PLUGIN_HOST", "/nonexistent/lblcheck-plugin-host", 1);
  const std::string message = setup_error_of(kMisbehavingPlugin);
  unsetenv("LBLCHECK_PLUGIN_HOST");
  EXPECT_MESSAGE_HAS(message, "LBLCHECK_PLUGIN_HOST=/nonexistent/lblcheck-plugin-host");
}

TEST(TransportSetupErrors, ExecOfAMissingCommand) {
  const std::string message = setup_error_of("exec:/nonexistent/estimator --flag");
  EXPECT_MESSAGE_HAS(message, "exec:/nonexistent/estimator --flag");
  EXPECT_MESSAGE_HAS(message, "status 127 (command not found)");
}

TEST(TransportSetupErrors, ExecOfACommandThatDoesNotSpeakTheProtocol) {
  const std::string message = setup_error_of("exec:echo hello");
  EXPECT_MESSAGE_HAS(message, "does not speak the lblcheck wire protocol");
  EXPECT_MESSAGE_HAS(message, "'hello'");
}

TEST(TransportSetupErrors, ExecOfAPeerWithAnotherProtocolVersion) {
  // A fake estimator written in shell: answers HELLO with protocol 4 (newer
  // than offered: against the protocol, which answers at most the offer).
  const std::string hello = "HELLO 4 1 estimator future 9.0";
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", wire::crc32(hello));
  const std::string message =
      setup_error_of("exec:read line; printf '%s*%s\\n' '" + hello + "' " + crc);
  EXPECT_MESSAGE_HAS(message, "version mismatch");
  EXPECT_MESSAGE_HAS(message, "lblcheck speaks wire protocol 3 with ABI 1");
  EXPECT_MESSAGE_HAS(message, "(future 9.0) speaks wire protocol 4 with ABI 1");
}

TEST(TransportSetupErrors, TcpConnectionRefused) {
  uint16_t port = 0;
  {
    wire::TcpAcceptor closed_again;  // a free port, then nobody listens on it
    port = closed_again.port();
  }
  const std::string message = setup_error_of("tcp://127.0.0.1:" + std::to_string(port));
  EXPECT_MESSAGE_HAS(message, "tcp://127.0.0.1:" + std::to_string(port));
  EXPECT_MESSAGE_HAS(message, "connection refused");
  EXPECT_MESSAGE_HAS(message, "is the estimator listening there?");
}

TEST(TransportSetupErrors, PluginHostConnectRefusedNamesTheHarnessAndExits2) {
  uint16_t port = 0;
  {
    wire::TcpAcceptor closed_again;
    port = closed_again.port();
  }
  const test_support::RunResult run = test_support::run_command(
      "'" + kPluginHost + "' --connect 127.0.0.1:" + std::to_string(port) + " builtin:reference",
      true);
  const std::string& message = run.output;
  EXPECT_EQ(run.exit_code, 2) << message;
  EXPECT_MESSAGE_HAS(message, "connection refused");
  EXPECT_MESSAGE_HAS(message, "lblcheck hil-serve");
}

TEST(TransportSetupErrors, NoChildIsLeftBehind) {
  setup_error_of("exec:/nonexistent/estimator");
  setup_error_of(test_plugins::kAbiNoEntry);
  EXPECT_TRUE(no_children_left());
}

}  // namespace
}  // namespace lblcheck::transport_test
