// The wire protocol's encoding (docs/protocol.md): the checksum, the tokens,
// and every message round-trips exactly; garbage is refused with a reason.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "transport/internal/wire_text.h"
#include "transport/wire_channel.h"
#include "transport/wire_checksum.h"
#include "transport/wire_messages.h"

namespace lblcheck::wire {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

TEST(WireChecksum, MatchesTheStandardCrc32CheckValue) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(
      seal_line("BYE"), "BYE*" + [] {
        char hex[9];
        std::snprintf(hex, sizeof hex, "%08x", crc32("BYE"));
        return std::string(hex);
      }() + "\n");
}

TEST(WireChecksum, UnsealAcceptsItsOwnLinesAndCarriageReturns) {
  std::string line = seal_line("PING 1 2 - - - - 0");
  line.pop_back();  // the '\n'
  std::string_view payload;
  std::string reason;
  ASSERT_TRUE(unseal_line(line, &payload, &reason)) << reason;
  EXPECT_EQ(payload, "PING 1 2 - - - - 0");
  ASSERT_TRUE(unseal_line(line + "\r", &payload, &reason)) << reason;
}

TEST(WireChecksum, DetectsTranspositionThatAnXorChecksumMisses) {
  std::string line = seal_line("FIX 1 OK 1 1.25 2 3 0 -");
  line.pop_back();
  std::string swapped = line;
  std::swap(swapped[12], swapped[13]);  // "1.25" -> "1.52"
  std::string_view payload;
  std::string reason;
  EXPECT_FALSE(unseal_line(swapped, &payload, &reason));
  EXPECT_NE(reason.find("bad checksum"), std::string::npos) << reason;
}

TEST(WireChecksum, RefusesMissingAndMalformedChecksums) {
  std::string_view payload;
  std::string reason;
  EXPECT_FALSE(unseal_line("garbage", &payload, &reason));
  EXPECT_NE(reason.find("without"), std::string::npos) << reason;
  EXPECT_FALSE(unseal_line("BYE*zzzzzzzz", &payload, &reason));
  EXPECT_NE(reason.find("malformed checksum"), std::string::npos) << reason;
  EXPECT_FALSE(unseal_line(std::string("\x01\xff*", 3), &payload, &reason));
  EXPECT_NE(reason.find("\\x01\\xff"), std::string::npos) << "control bytes are shown escaped";
}

RC_GTEST_PROP(WireText, NumbersRoundTripBitExactly, (uint64_t bits)) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  std::string out;
  append_number(out, value);
  TokenReader reader(out, "TEST");
  const double back = reader.number("value");
  RC_ASSERT(reader.finish());
  if (std::isnan(value)) {
    RC_ASSERT(std::isnan(back));
  } else {
    RC_ASSERT(same_bits(value, back));
  }
}

RC_GTEST_PROP(WireText, TextRoundTripsAndIsOneToken, (std::string text)) {
  if (text.size() > kMaxTextBytes) {
    text.resize(kMaxTextBytes);
  }
  std::string out;
  append_text(out, text);
  RC_ASSERT(out.find(' ') == std::string::npos);
  RC_ASSERT(out.find('*') == std::string::npos);
  RC_ASSERT(out.find('\n') == std::string::npos);
  TokenReader reader(out, "TEST");
  RC_ASSERT(reader.text("text") == text);
  RC_ASSERT(reader.finish());
}

TEST(WireText, EmptyAndDashTextsAreDistinct) {
  std::string empty, dash;
  append_text(empty, "");
  append_text(dash, "-");
  EXPECT_EQ(empty, "-");
  EXPECT_EQ(dash, "%2D");
}

TEST(WireText, ReaderNamesTheFieldThatFailed) {
  TokenReader reader("12 abc", "PING");
  reader.u64("id", 100);
  reader.number("t_s");
  EXPECT_FALSE(reader.ok());
  EXPECT_NE(reader.error().find("malformed PING: field 't_s'"), std::string::npos)
      << reader.error();
  TokenReader twice("1  2", "PING");
  twice.u64("a", 9);
  twice.u64("b", 9);
  EXPECT_FALSE(twice.ok());
  TokenReader extra("1 2", "BYE");
  extra.u64("a", 9);
  EXPECT_FALSE(extra.finish());
}

TEST(WireMessages, PingRoundTripsWithNoReplyDepthAndPrior) {
  PingRequest in;
  in.id = 18446744073709551615ull;
  in.ping.t_s = 0.1;
  in.ping.twtt_s = {0.0942809041582063, kNaN, -0.0, std::numeric_limits<double>::infinity()};
  in.ping.depth_m = kNaN;  // present but NaN: distinct from absent
  in.ping.prior_pos_end_m = Vec3(1.0 / 3.0, -2e-300, 5e300);
  std::string payload;
  encode_ping(in, &payload);
  EXPECT_NE(payload.find(" 4 0.0942809041582063 - -0 inf"), std::string::npos) << payload;
  PingRequest out;
  std::string reason;
  ASSERT_TRUE(decode_ping(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.id, in.id);
  EXPECT_TRUE(same_bits(out.ping.t_s, in.ping.t_s));
  ASSERT_EQ(out.ping.twtt_s.size(), 4u);
  EXPECT_TRUE(same_bits(out.ping.twtt_s[0], in.ping.twtt_s[0]));
  EXPECT_TRUE(std::isnan(out.ping.twtt_s[1]));
  EXPECT_TRUE(same_bits(out.ping.twtt_s[2], -0.0));
  EXPECT_TRUE(std::isinf(out.ping.twtt_s[3]));
  ASSERT_TRUE(out.ping.depth_m.has_value());
  EXPECT_TRUE(std::isnan(*out.ping.depth_m));
  ASSERT_TRUE(out.ping.prior_pos_end_m.has_value());
  EXPECT_TRUE(same_bits(out.ping.prior_pos_end_m->x(), 1.0 / 3.0));

  PingRequest bare;
  bare.ping.twtt_s = {1.0};
  encode_ping(bare, &payload);
  EXPECT_EQ(payload, "PING 0 0 - - - - 1 1");
  ASSERT_TRUE(decode_ping(payload, &out, &reason)) << reason;
  EXPECT_FALSE(out.ping.depth_m.has_value());
  EXPECT_FALSE(out.ping.prior_pos_end_m.has_value());
}

TEST(WireMessages, PingRefusesAPartialPriorAndTooManyBeacons) {
  PingRequest out;
  std::string reason;
  EXPECT_FALSE(decode_ping("PING 1 0 - 1 - - 1 0.1", &out, &reason));
  EXPECT_NE(reason.find("prior"), std::string::npos) << reason;
  EXPECT_FALSE(decode_ping("PING 1 0 - - - - 17 0.1", &out, &reason));
  EXPECT_NE(reason.find("num_beacons"), std::string::npos) << reason;
  EXPECT_FALSE(decode_ping("PING 1 0 - - - - 2 0.1", &out, &reason));
  EXPECT_NE(reason.find("missing"), std::string::npos) << reason;
}

TEST(WireMessages, FixRoundTripsWithCovarianceAndReason) {
  FixOutcome in;
  in.kind = FixKind::kOk;
  in.pos_end_m = Vec3(48.60982949322515, -0.1, 1e-310);
  Eigen::Matrix3d cov;
  cov << 1, 2, 3, 4, 5, 6, 7, 8, 9.000000000000002;
  in.covariance_m2 = cov;
  in.reason = "converged: 4 iterations * 100% done";
  std::string payload;
  encode_fix(77, in, &payload);
  FixReply out;
  std::string reason;
  ASSERT_TRUE(decode_fix(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.id, 77u);
  EXPECT_EQ(out.outcome.kind, FixKind::kOk);
  ASSERT_TRUE(out.outcome.pos_end_m.has_value());
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(same_bits((*out.outcome.pos_end_m)[i], (*in.pos_end_m)[i]));
  }
  ASSERT_TRUE(out.outcome.covariance_m2.has_value());
  EXPECT_EQ(*out.outcome.covariance_m2, cov) << "row-major on the wire, same matrix back";
  EXPECT_EQ(out.outcome.reason, in.reason);
}

TEST(WireMessages, FixFlagsAndUsedBeaconsTravelInVersion2Only) {
  FixOutcome in;
  in.kind = FixKind::kOk;
  in.pos_end_m = Vec3(1, 2, 3);
  in.flags = kFlagOutlier | kFlagAmbiguous;
  in.used_beacons = 0b11011;
  std::string payload;
  encode_fix(5, in, &payload);
  EXPECT_EQ(payload, "FIX 5 OK 1 1 2 3 0 - 3 27");
  FixReply out;
  std::string reason;
  ASSERT_TRUE(decode_fix(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.outcome.flags, in.flags);
  EXPECT_EQ(out.outcome.used_beacons, in.used_beacons);
  encode_fix(5, in, &payload, 1);
  EXPECT_EQ(payload, "FIX 5 OK 1 1 2 3 0 -");
  ASSERT_TRUE(decode_fix(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.outcome.flags, 0u) << "a version-1 FIX says nothing";
  EXPECT_EQ(out.outcome.used_beacons, 0u);
  EXPECT_FALSE(decode_fix("FIX 5 OK 1 1 2 3 0 - 3", &out, &reason)) << "both or neither";
  EXPECT_FALSE(decode_fix("FIX 5 OK 1 1 2 3 0 - 3 65536", &out, &reason)) << "16 beacons";
}

TEST(WireMessages, ReadyCarriesCapabilitiesInVersion2) {
  ReadyReply in{"builtin:reference", 31, 16};
  std::string payload;
  encode_ready(in, &payload);
  EXPECT_EQ(payload, "READY builtin:reference 31 16");
  ReadyReply out;
  std::string reason;
  ASSERT_TRUE(decode_ready(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.capabilities, 31u);
  EXPECT_EQ(out.max_beacons, 16u);
  encode_ready(in, &payload, 1);
  EXPECT_EQ(payload, "READY builtin:reference");
  ASSERT_TRUE(decode_ready(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.capabilities, 0u);
  EXPECT_EQ(out.max_beacons, 0u);
  EXPECT_FALSE(decode_ready("READY x 1 17", &out, &reason)) << "at most 16 beacons";
}

TEST(WireMessages, FixStatusesAndTransportFailures) {
  FixOutcome crash;
  crash.kind = FixKind::kCrash;
  crash.reason = "killed";
  std::string payload;
  encode_fix(1, crash, &payload);
  FixReply out;
  std::string reason;
  ASSERT_TRUE(decode_fix(payload, &out, &reason)) << reason;
  EXPECT_EQ(out.outcome.kind, FixKind::kError);
  EXPECT_EQ(out.outcome.reason, "CRASH: killed");
  EXPECT_FALSE(decode_fix("FIX 1 MAYBE 0 nan nan nan 0 -", &out, &reason));
  EXPECT_NE(reason.find("unknown status 'MAYBE'"), std::string::npos) << reason;
  EXPECT_FALSE(decode_fix("FIX 1 OK 1 1 2 3 4 1 2 3 4 -", &out, &reason));
  EXPECT_NE(reason.find("0 or 9"), std::string::npos) << reason;
}

TEST(WireMessages, HandshakeConfigAndErrorRoundTrip) {
  Hello hello;
  hello.role = "harness";
  hello.software = "lblcheck";
  hello.software_version = "0.1.0";
  std::string payload;
  encode_hello(hello, &payload);
  EXPECT_EQ(payload, "HELLO 3 1 harness lblcheck 0.1.0");
  Hello back;
  std::string reason;
  ASSERT_TRUE(decode_hello(payload, &back, &reason)) << reason;
  EXPECT_EQ(back.software, "lblcheck");

  ConfigHeader config;
  config.seed = 42;
  config.sound_speed_mps = 1535;
  config.turnaround_s = 0.0125;
  config.num_beacons = 4;
  config.num_options = 2;
  config.timing_sigma_s = 1e-5;
  encode_config(config, &payload, 1);
  EXPECT_EQ(payload, "CONFIG 42 1535 0.0125 4 2") << "version 1: no timing sigma";
  ConfigHeader config_back;
  ASSERT_TRUE(decode_config(payload, &config_back, &reason)) << reason;
  EXPECT_EQ(config_back.num_options, 2u);
  EXPECT_EQ(config_back.timing_sigma_s, 0.0);
  encode_config(config, &payload, 2);
  EXPECT_EQ(payload, "CONFIG 42 1535 0.0125 4 2 1e-05");
  ASSERT_TRUE(decode_config(payload, &config_back, &reason)) << reason;
  EXPECT_EQ(config_back.timing_sigma_s, 1e-5);
  EXPECT_FALSE(config_back.one_way);
  config.one_way = true;
  encode_config(config, &payload);
  EXPECT_EQ(payload, "CONFIG 42 1535 0.0125 4 2 1e-05 1") << "version 3: the ranging";
  ASSERT_TRUE(decode_config(payload, &config_back, &reason)) << reason;
  EXPECT_TRUE(config_back.one_way);
  EXPECT_FALSE(decode_config("CONFIG 42 1535 0 17 0", &config_back, &reason));

  BeaconLine beacon{2, Beacon{"B 3", Vec3(100, 100, 10)}};
  encode_beacon(beacon, &payload, 2);
  EXPECT_EQ(payload, "BEACON 2 B%203 100 100 10");
  BeaconLine beacon_back;
  ASSERT_TRUE(decode_beacon(payload, &beacon_back, &reason)) << reason;
  EXPECT_EQ(beacon_back.beacon.id, "B 3");
  EXPECT_FALSE(beacon_back.beacon.turnaround_s) << "version 2: the config's delay";
  beacon.beacon.turnaround_s = 0.0125;
  beacon.beacon.reply_channel = 4;
  encode_beacon(beacon, &payload);
  EXPECT_EQ(payload, "BEACON 2 B%203 100 100 10 0.0125 4") << "version 3: its own delay, channel";
  ASSERT_TRUE(decode_beacon(payload, &beacon_back, &reason)) << reason;
  EXPECT_EQ(beacon_back.beacon.turnaround_s, 0.0125);
  EXPECT_EQ(beacon_back.beacon.reply_channel, 4);
  EXPECT_FALSE(decode_beacon("BEACON 2 B3 100 100 10 0.01 -1", &beacon_back, &reason));

  OptionLine option{"max_iterations", "20"};
  encode_option(option, &payload);
  OptionLine option_back;
  ASSERT_TRUE(decode_option(payload, &option_back, &reason)) << reason;
  EXPECT_EQ(option_back.value, "20");
  EXPECT_FALSE(decode_option("OPTION - x", &option_back, &reason)) << "empty key";

  encode_error({"version", "speaks 2, not 1"}, &payload);
  ErrorReply error;
  ASSERT_TRUE(decode_error(payload, &error, &reason)) << reason;
  EXPECT_EQ(error.text, "speaks 2, not 1");
  EXPECT_EQ(message_type("FIXED 1"), MessageType::kUnknown);
  EXPECT_EQ(message_type("FIX 1"), MessageType::kFix);
}

TEST(WireMessages, ClosedLoopPlanNavAndHelmRoundTrip) {
  std::string payload;
  std::string reason;
  encode_plan({1.5, 20}, &payload);
  EXPECT_EQ(payload, "PLAN 1.5 20");
  PlanHeader plan;
  ASSERT_TRUE(decode_plan(payload, &plan, &reason)) << reason;
  EXPECT_EQ(plan.num_waypoints, 20u);
  EXPECT_DOUBLE_EQ(plan.speed_mps, 1.5);
  EXPECT_FALSE(decode_plan("PLAN 1.5 4097", &plan, &reason)) << "over kMaxWaypoints";

  encode_waypoint({3, Vec3(20, 90, 10)}, &payload);
  EXPECT_EQ(payload, "WAYPOINT 3 20 90 10");
  WaypointLine waypoint;
  ASSERT_TRUE(decode_waypoint(payload, &waypoint, &reason)) << reason;
  EXPECT_EQ(waypoint.index, 3u);
  EXPECT_EQ(waypoint.pos_end_m, Vec3(20, 90, 10));

  NavRequest nav;
  nav.id = 7;
  nav.t_s = 12.3;
  nav.heading_deg = 359.9;
  nav.speed_mps = 0.1;
  encode_nav(nav, &payload);
  EXPECT_EQ(payload, "NAV 7 12.3 - 359.9 0.1") << "no depth reading is '-'";
  NavRequest nav_back;
  ASSERT_TRUE(decode_nav(payload, &nav_back, &reason)) << reason;
  EXPECT_FALSE(nav_back.depth_m.has_value());
  EXPECT_DOUBLE_EQ(nav_back.heading_deg, 359.9);
  nav.depth_m = 10.0;
  encode_nav(nav, &payload);
  ASSERT_TRUE(decode_nav(payload, &nav_back, &reason)) << reason;
  EXPECT_EQ(nav_back.depth_m, 10.0);

  encode_helm({7, 90.5, 1.5, false}, &payload);
  EXPECT_EQ(payload, "HELM 7 90.5 1.5 RUN");
  HelmReply helm;
  ASSERT_TRUE(decode_helm(payload, &helm, &reason)) << reason;
  EXPECT_EQ(helm.id, 7u);
  EXPECT_FALSE(helm.done);
  encode_helm({8, 0, 0, true}, &payload);
  EXPECT_EQ(payload, "HELM 8 0 0 DONE");
  ASSERT_TRUE(decode_helm(payload, &helm, &reason)) << reason;
  EXPECT_TRUE(helm.done);

  EXPECT_EQ(message_type("PLAN 1 2"), MessageType::kPlan);
  EXPECT_EQ(message_type("WAYPOINT 0 1 2 3"), MessageType::kWaypoint);
  EXPECT_EQ(message_type("NAV 1"), MessageType::kNav);
  EXPECT_EQ(message_type("HELM 1"), MessageType::kHelm);
}

TEST(WireMessages, HelmRefusesSetPointsTheVehicleCannotObey) {
  HelmReply helm;
  std::string reason;
  EXPECT_FALSE(decode_helm("HELM 1 nan 1.5 RUN", &helm, &reason));
  EXPECT_NE(reason.find("heading_deg"), std::string::npos) << reason;
  EXPECT_FALSE(decode_helm("HELM 1 inf 1.5 RUN", &helm, &reason));
  EXPECT_FALSE(decode_helm("HELM 1 90 -0.5 RUN", &helm, &reason));
  EXPECT_NE(reason.find("speed_mps"), std::string::npos) << reason;
  EXPECT_FALSE(decode_helm("HELM 1 90 nan RUN", &helm, &reason));
  EXPECT_FALSE(decode_helm("HELM 1 90 1 MAYBE", &helm, &reason));
  EXPECT_NE(reason.find("RUN or DONE"), std::string::npos) << reason;
  EXPECT_FALSE(decode_helm("HELM 1 90 1", &helm, &reason)) << "missing state";
  EXPECT_FALSE(decode_helm("HELM 1 90 1 RUN extra", &helm, &reason)) << "trailing token";
}

TEST(WireMessages, DecodeAsNamedDispatchesOnTheFirstToken) {
  std::string reason;
  for (const char* ok : {"OPTION gain 0.5", "ERROR input bad%20ping", "RESET", "BYE",
                         "HELM 1 90 1.5 DONE", "NAV 1 0 - 0 0", "WAYPOINT 0 1 2 3", "PLAN 1 2"}) {
    EXPECT_TRUE(decode_as_named(ok, &reason)) << ok << ": " << reason;
  }
  EXPECT_FALSE(decode_as_named("NONSENSE 1", &reason));
  EXPECT_NE(reason.find("unknown message type 'NONSENSE'"), std::string::npos) << reason;
  EXPECT_FALSE(decode_as_named("RESET now", &reason));
  EXPECT_FALSE(decode_as_named("HELM 1 nan 1.5 RUN", &reason)) << "decoded by its own rules";
  EXPECT_FALSE(decode_as_named("", &reason));
}

TEST(WireMessages, LongestMessagesFitTheBound) {
  PingRequest ping;
  ping.id = UINT64_MAX;
  ping.ping.t_s = -1.2345678901234567e-300;
  ping.ping.depth_m = -1.2345678901234567e-300;
  ping.ping.prior_pos_end_m = Vec3::Constant(-1.2345678901234567e-300);
  ping.ping.twtt_s.assign(kMaxBeacons, -1.2345678901234567e-300);
  std::string payload;
  encode_ping(ping, &payload);
  EXPECT_LT(payload.size() + 10, kMaxLineBytes);
  FixOutcome fix;
  fix.pos_end_m = Vec3::Constant(-1.2345678901234567e-300);
  fix.covariance_m2 = Eigen::Matrix3d::Constant(-1.2345678901234567e-300);
  fix.reason = std::string(5000, '\x01');  // worst case: every byte escaped, then cut
  fix.flags = UINT32_MAX;
  fix.used_beacons = UINT32_MAX;
  encode_fix(UINT64_MAX, fix, &payload);
  EXPECT_LT(payload.size() + 10, kMaxLineBytes);
}

TEST(WireLineBuffer, SplitsLinesAndDropsOverlongOnesThenResynchronises) {
  LineBuffer lines;
  std::string_view line;
  lines.append("AB\nC", 4);
  ASSERT_EQ(lines.next_line(&line), LineBuffer::Next::kLine);
  EXPECT_EQ(line, "AB");
  EXPECT_EQ(lines.next_line(&line), LineBuffer::Next::kNeedMore);
  EXPECT_EQ(lines.partial(), "C");
  const std::string huge(kMaxLineBytes + 10, 'x');
  lines.append(huge.data(), huge.size());
  EXPECT_EQ(lines.next_line(&line), LineBuffer::Next::kTooLong);
  lines.append("yyy\nOK\n", 7);  // the tail of the long line, then a good one
  ASSERT_EQ(lines.next_line(&line), LineBuffer::Next::kLine);
  EXPECT_EQ(line, "OK");
  const std::string exactly(kMaxLineBytes - 1, 'z');
  lines.append((exactly + "\n").data(), exactly.size() + 1);
  ASSERT_EQ(lines.next_line(&line), LineBuffer::Next::kLine) << "4096 bytes with '\\n' is allowed";
  const std::string over(kMaxLineBytes, 'z');
  lines.append((over + "\n").data(), over.size() + 1);
  EXPECT_EQ(lines.next_line(&line), LineBuffer::Next::kTooLong);
}

}  // namespace
}  // namespace lblcheck::wire

namespace lblcheck::wire {
namespace {

// The fast CRC must equal the ten-line bitwise loop of docs/protocol.md.
uint32_t bitwise_crc32(std::string_view bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
  }
  return crc ^ 0xFFFFFFFFu;
}

RC_GTEST_PROP(WireChecksum, EqualsTheBitwiseLoopOfTheProtocolDocument, (const std::string& bytes)) {
  RC_ASSERT(crc32(bytes) == bitwise_crc32(bytes));
}

}  // namespace
}  // namespace lblcheck::wire

namespace lblcheck::wire {
namespace {

// The session in docs/protocol.md is a test vector for implementers: every
// line of it must carry a correct checksum and decode.
TEST(WireProtocolDocument, ExampleSessionLinesAreValidMessages) {
  std::ifstream doc(std::string(LBLCHECK_SOURCE_DIR) + "/docs/protocol.md");
  ASSERT_TRUE(doc) << "docs/protocol.md";
  std::string line;
  int checked = 0;
  while (std::getline(doc, line)) {
    if (!line.starts_with("    > ") && !line.starts_with("    < ")) {
      continue;
    }
    std::string_view payload;
    std::string reason;
    const std::string sealed = line.substr(6);  // payload points into it
    ASSERT_TRUE(unseal_line(sealed, &payload, &reason)) << reason;
    EXPECT_TRUE(decode_as_named(payload, &reason)) << reason << ": " << payload;
    ++checked;
  }
  EXPECT_GE(checked, 23);
}

}  // namespace
}  // namespace lblcheck::wire
