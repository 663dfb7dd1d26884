#include "tests/transport/transport_test_support.h"

#include <errno.h>
#include <sys/wait.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "core/errors.h"
#include "core/sanitizer_build.h"
#include "lblcheck/conformance/battery.h"
#include "transport/wire_channel.h"

namespace lblcheck::transport_test {

#if defined(LBLCHECK_ADDRESS_SANITIZER)
namespace {
// Under AddressSanitizer, a child that segfaults would print a report and
// exit(1); these tests want the real signal, as a user's build gets it.
// ASAN_OPTIONS is read at start-up, so this reaches child processes only.
const bool kChildrenGetRealSignals = [] {
  const char* existing = std::getenv("ASAN_OPTIONS");
  std::string options = existing != nullptr ? std::string(existing) + ":" : "";
  setenv("ASAN_OPTIONS", (options + "handle_segv=0:handle_abort=0").c_str(), 1);
  return true;
}();
}  // namespace
#endif

EstimatorOptions options_with_timeout(double fix_timeout_s) {
  EstimatorOptions options;
  options.fix_timeout_s = fix_timeout_s;
  return options;
}

std::vector<Ping> varied_pings(const LblConfig& config) {
  using conformance::exact_ping;
  std::vector<Ping> pings;
  double t_s = 0.0;
  auto add = [&](Ping ping) {
    ping.t_s = t_s;
    t_s += 1.0;
    pings.push_back(std::move(ping));
  };
  for (const Vec3& truth : {Vec3(50, 50, 10), Vec3(12.5, 80.25, 7), Vec3(130, -20, 15),
                            Vec3(99.5, 0.5, 10), Vec3(33.3, 66.6, 18)}) {
    add(exact_ping(config, truth, true));
    add(exact_ping(config, truth, false));
  }
  Ping dropout = exact_ping(config, Vec3(30, 65, 10));
  dropout.twtt_s[2] = std::numeric_limits<double>::quiet_NaN();
  add(dropout);
  Ping with_prior = exact_ping(config, Vec3(70, 20, 14), false);
  with_prior.prior_pos_end_m = Vec3(68, 22, 13);
  add(with_prior);
  Ping too_few = exact_ping(config, Vec3(30, 65, 10));
  too_few.twtt_s[0] = too_few.twtt_s[1] = std::numeric_limits<double>::quiet_NaN();
  add(too_few);
  Ping nan_depth = exact_ping(config, Vec3(30, 65, 10));
  nan_depth.depth_m = std::numeric_limits<double>::quiet_NaN();
  add(nan_depth);
  Ping negative = exact_ping(config, Vec3(30, 65, 10));
  negative.twtt_s[1] = -0.01;
  add(negative);
  Ping infinite = exact_ping(config, Vec3(30, 65, 10));
  infinite.twtt_s[3] = std::numeric_limits<double>::infinity();
  add(infinite);
  Ping wrong_count = exact_ping(config, Vec3(30, 65, 10));
  wrong_count.twtt_s.pop_back();
  add(wrong_count);
  return pings;
}

ListeningHost::ListeningHost(const std::string& spec) {
  process_ = std::make_unique<wire::ProcessLink>(
      std::vector<std::string>{kPluginHost, "--listen", "127.0.0.1:0", "--", spec},
      "listening plugin host", false);
  wire::WireChannel channel(process_->read_fd(), process_->write_fd(), false);
  std::string_view line;
  const auto event = channel.next_line(wire::Clock::now() + std::chrono::seconds(20), &line);
  const std::string prefix = "listening on 127.0.0.1:";
  if (event != wire::ChannelEvent::kLine || !std::string(line).starts_with(prefix)) {
    throw SetupError("the listening plugin host did not report its port");
  }
  port_ = static_cast<uint16_t>(std::stoi(std::string(line.substr(prefix.size()))));
}

namespace {

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) {
    return true;
  }
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

std::string show(const FixOutcome& f) {
  char text[200];
  const Vec3 p = position_or_nan(f);
  std::snprintf(text, sizeof text, "%s valid=%d (%.17g, %.17g, %.17g) cov=%d", to_string(f.kind),
                f.pos_end_m ? 1 : 0, p.x(), p.y(), p.z(), f.covariance_m2 ? 1 : 0);
  return std::string(text) + " flags=" + std::to_string(f.flags) +
         " used_beacons=" + std::to_string(f.used_beacons) + " reason='" + f.reason + "'";
}

}  // namespace

::testing::AssertionResult same_outcome(const FixOutcome& expected, const FixOutcome& actual) {
  bool same = expected.kind == actual.kind &&
              expected.pos_end_m.has_value() == actual.pos_end_m.has_value() &&
              expected.reason == actual.reason && expected.flags == actual.flags &&
              expected.used_beacons == actual.used_beacons &&
              expected.covariance_m2.has_value() == actual.covariance_m2.has_value();
  for (int i = 0; i < 3 && same && expected.pos_end_m; ++i) {
    same = same_bits((*expected.pos_end_m)[i], (*actual.pos_end_m)[i]);
  }
  if (same && expected.covariance_m2) {
    for (int i = 0; i < 9 && same; ++i) {
      same = same_bits(expected.covariance_m2->data()[i], actual.covariance_m2->data()[i]);
    }
  }
  if (same) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "expected " << show(expected) << "\n  actual   " << show(actual);
}

bool no_children_left() {
  int status = 0;
  const pid_t rc = waitpid(-1, &status, WNOHANG);
  return rc < 0 && errno == ECHILD;
}

}  // namespace lblcheck::transport_test
