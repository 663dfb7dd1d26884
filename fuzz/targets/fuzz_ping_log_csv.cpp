// libFuzzer target: ping-log CSV text through parse_ping_log, against the
// paper scenario with an origin (so lat/lon truth is read too). Malformed
// text must be an InputError; a crash or another exception is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "logs/ping_log.h"
#include "scenarios/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const lblcheck::Scenario scenario = [] {
    lblcheck::Scenario s = lblcheck::load_scenario("paper");
    s.origin = lblcheck::LatLon{43.28, 5.35};
    return s;
  }();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const lblcheck::logs::PingLog log = lblcheck::logs::parse_ping_log(text, "fuzz.csv", scenario);
    for (const lblcheck::logs::LoggedPing& p : log.pings) {
      if (p.twtt_s.size() != scenario.beacons.size()) __builtin_trap();  // one per beacon, always
    }
  } catch (const lblcheck::InputError&) {
    // bad input, reported
  }
  return 0;
}
