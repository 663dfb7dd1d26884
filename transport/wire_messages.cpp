#include "transport/wire_messages.h"

#include <algorithm>
#include <cmath>

#include "transport/internal/wire_text.h"

namespace lblcheck::wire {
namespace {

struct StatusName {
  FixKind kind;
  const char* name;
};
constexpr StatusName kStatusNames[] = {{FixKind::kOk, "OK"},
                                       {FixKind::kNoFix, "NO_FIX"},
                                       {FixKind::kInvalidInput, "INVALID_INPUT"},
                                       {FixKind::kError, "ERROR"}};

const char* status_name(FixKind kind) {
  for (const auto& s : kStatusNames) {
    if (s.kind == kind) {
      return s.name;
    }
  }
  return "ERROR";  // kCrash / kTimeout of a served client
}

// Checks the message name (the first token) and returns a reader on the rest.
bool expect_name(TokenReader& reader, std::string_view name) {
  const std::string_view tok = reader.token("message type");
  if (reader.ok() && tok != name) {
    reader.fail("message type", "expected " + std::string(name));
  }
  return reader.ok();
}

// used_beacons has one bit per beacon.
constexpr uint64_t kAllBeacons = (uint64_t{1} << kMaxBeacons) - 1;

bool done(TokenReader& reader, std::string* reason) {
  if (reader.finish()) {
    return true;
  }
  *reason = reader.error();
  return false;
}

}  // namespace

MessageType message_type(std::string_view payload) {
  const std::string_view name = payload.substr(0, payload.find(' '));
  if (name == "PING") {
    return MessageType::kPing;
  }
  if (name == "FIX") {
    return MessageType::kFix;
  }
  if (name == "HELLO") {
    return MessageType::kHello;
  }
  if (name == "CONFIG") {
    return MessageType::kConfig;
  }
  if (name == "BEACON") {
    return MessageType::kBeacon;
  }
  if (name == "OPTION") {
    return MessageType::kOption;
  }
  if (name == "READY") {
    return MessageType::kReady;
  }
  if (name == "RESET") {
    return MessageType::kReset;
  }
  if (name == "ERROR") {
    return MessageType::kError;
  }
  if (name == "BYE") {
    return MessageType::kBye;
  }
  if (name == "NAV") {
    return MessageType::kNav;
  }
  if (name == "HELM") {
    return MessageType::kHelm;
  }
  if (name == "PLAN") {
    return MessageType::kPlan;
  }
  if (name == "WAYPOINT") {
    return MessageType::kWaypoint;
  }
  return MessageType::kUnknown;
}

void encode_hello(const Hello& hello, std::string* payload) {
  std::string& out = *payload;
  out = "HELLO ";
  append_uint(out, hello.protocol_version);
  out += ' ';
  append_uint(out, hello.abi_version);
  out += ' ';
  append_text(out, hello.role);
  out += ' ';
  append_text(out, hello.software);
  out += ' ';
  append_text(out, hello.software_version);
}

bool decode_hello(std::string_view payload, Hello* out, std::string* reason) {
  TokenReader r(payload, "HELLO");
  expect_name(r, "HELLO");
  out->protocol_version = static_cast<uint32_t>(r.u64("protocol_version", UINT32_MAX));
  out->abi_version = static_cast<uint32_t>(r.u64("abi_version", UINT32_MAX));
  out->role = r.text("role");
  out->software = r.text("software");
  out->software_version = r.text("software_version");
  return done(r, reason);
}

void encode_config(const ConfigHeader& config, std::string* payload, uint32_t version) {
  std::string& out = *payload;
  out = "CONFIG ";
  append_uint(out, config.seed);
  out += ' ';
  append_number(out, config.sound_speed_mps);
  out += ' ';
  append_number(out, config.turnaround_s);
  out += ' ';
  append_uint(out, config.num_beacons);
  out += ' ';
  append_uint(out, config.num_options);
  if (version >= 2) {
    out += ' ';
    append_number(out, config.timing_sigma_s);
  }
  if (version >= 3) {
    out += ' ';
    append_uint(out, config.one_way ? 1 : 0);
  }
}

bool decode_config(std::string_view payload, ConfigHeader* out, std::string* reason) {
  TokenReader r(payload, "CONFIG");
  expect_name(r, "CONFIG");
  out->seed = r.u64("seed", UINT64_MAX);
  out->sound_speed_mps = r.number("sound_speed_mps");
  out->turnaround_s = r.number("turnaround_s");
  out->num_beacons = static_cast<uint32_t>(r.u64("num_beacons", kMaxBeacons));
  out->num_options = static_cast<uint32_t>(r.u64("num_options", kMaxOptions));
  out->timing_sigma_s = 0.0;
  out->one_way = false;
  if (r.has_more()) {  // version 2
    out->timing_sigma_s = r.number("timing_sigma_s");
  }
  if (r.has_more()) {  // version 3
    out->one_way = r.u64("one_way", 1) != 0;
  }
  return done(r, reason);
}

void encode_beacon(const BeaconLine& beacon, std::string* payload, uint32_t version) {
  std::string& out = *payload;
  out = "BEACON ";
  append_uint(out, beacon.index);
  out += ' ';
  append_text(out, beacon.beacon.id);
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    append_number(out, beacon.beacon.pos_end_m[axis]);
  }
  if (version >= 3) {
    out += ' ';
    append_number(out, beacon.beacon.turnaround_s.value_or(0.0));
    out += ' ';
    append_uint(out, static_cast<uint64_t>(std::max(beacon.beacon.reply_channel, 0)));
  }
}

bool decode_beacon(std::string_view payload, BeaconLine* out, std::string* reason) {
  TokenReader r(payload, "BEACON");
  expect_name(r, "BEACON");
  out->index = static_cast<uint32_t>(r.u64("index", kMaxBeacons - 1));
  out->beacon.id = r.text("id");
  out->beacon.pos_end_m.x() = r.number("x_m");
  out->beacon.pos_end_m.y() = r.number("y_m");
  out->beacon.pos_end_m.z() = r.number("z_m");
  out->beacon.turnaround_s.reset();
  out->beacon.reply_channel = 0;
  if (r.has_more()) {  // version 3
    out->beacon.turnaround_s = r.number("turnaround_s");
    out->beacon.reply_channel = static_cast<int>(r.u64("reply_channel", kMaxReplyChannel));
  }
  return done(r, reason);
}

void encode_option(const OptionLine& option, std::string* payload) {
  std::string& out = *payload;
  out = "OPTION ";
  append_text(out, option.key);
  out += ' ';
  append_text(out, option.value);
}

bool decode_option(std::string_view payload, OptionLine* out, std::string* reason) {
  TokenReader r(payload, "OPTION");
  expect_name(r, "OPTION");
  out->key = r.text("key");
  out->value = r.text("value");
  if (r.ok() && out->key.empty()) {
    r.fail("key", "empty");
  }
  return done(r, reason);
}

void encode_ready(std::string_view description, std::string* payload) {
  std::string& out = *payload;
  out = "READY ";
  append_text(out, description);
}

void encode_ready(const ReadyReply& ready, std::string* payload, uint32_t version) {
  encode_ready(ready.description, payload);
  if (version >= 2) {
    std::string& out = *payload;
    out += ' ';
    append_uint(out, ready.capabilities);
    out += ' ';
    append_uint(out, ready.max_beacons);
  }
}

bool decode_ready(std::string_view payload, ReadyReply* out, std::string* reason) {
  TokenReader r(payload, "READY");
  expect_name(r, "READY");
  out->description = r.text("description");
  out->capabilities = 0;
  out->max_beacons = 0;
  if (r.has_more()) {  // version 2
    out->capabilities = static_cast<uint32_t>(r.u64("capabilities", UINT32_MAX));
    out->max_beacons = static_cast<uint32_t>(r.u64("max_beacons", kMaxBeacons));
  }
  return done(r, reason);
}

bool decode_ready(std::string_view payload, std::string* description, std::string* reason) {
  ReadyReply ready;
  const bool ok = decode_ready(payload, &ready, reason);
  *description = std::move(ready.description);
  return ok;
}

void encode_ping(const PingRequest& request, std::string* payload) {
  const Ping& ping = request.ping;
  std::string& out = *payload;
  out = "PING ";
  append_uint(out, request.id);
  out += ' ';
  append_number(out, ping.t_s);
  out += ' ';
  append_optional_number(out, ping.depth_m);
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    if (ping.prior_pos_end_m) {
      append_number(out, (*ping.prior_pos_end_m)[axis]);
    } else {
      out += '-';
    }
  }
  out += ' ';
  append_uint(out, ping.twtt_s.size());
  for (double twtt_s : ping.twtt_s) {
    out += ' ';
    // NaN is the ABI's "no reply"; on the wire it is the explicit token "-".
    if (std::isnan(twtt_s)) {
      out += '-';
    } else {
      append_number(out, twtt_s);
    }
  }
}

bool decode_ping(std::string_view payload, PingRequest* out, std::string* reason) {
  TokenReader r(payload, "PING");
  expect_name(r, "PING");
  out->id = r.u64("id", UINT64_MAX);
  Ping& ping = out->ping;
  ping.t_s = r.number("t_s");
  ping.depth_m = r.optional_number("depth_m");
  const std::optional<double> px = r.optional_number("prior_x_m");
  const std::optional<double> py = r.optional_number("prior_y_m");
  const std::optional<double> pz = r.optional_number("prior_z_m");
  if (r.ok() && (px.has_value() != py.has_value() || px.has_value() != pz.has_value())) {
    r.fail("prior_x_m", "a prior needs all three coordinates or none");
  }
  ping.prior_pos_end_m.reset();
  if (px && py && pz) {
    ping.prior_pos_end_m = Vec3(*px, *py, *pz);
  }
  const uint64_t n = r.u64("num_beacons", kMaxBeacons);
  ping.twtt_s.assign(r.ok() ? n : 0, std::nan(""));
  for (double& twtt_s : ping.twtt_s) {
    const std::optional<double> value = r.optional_number("twtt_s");
    if (value) {
      twtt_s = *value;
    }
  }
  return done(r, reason);
}

void encode_fix(uint64_t id, const FixOutcome& outcome, std::string* payload, uint32_t version) {
  std::string& out = *payload;
  out = "FIX ";
  append_uint(out, id);
  out += ' ';
  out += status_name(outcome.kind);
  out += outcome.pos_end_m ? " 1" : " 0";
  const Vec3 pos_end_m = position_or_nan(outcome);
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    append_number(out, pos_end_m[axis]);
  }
  if (outcome.covariance_m2) {
    out += " 9";
    // Row-major, as in the ABI.
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        out += ' ';
        append_number(out, (*outcome.covariance_m2)(row, col));
      }
    }
  } else {
    out += " 0";
  }
  out += ' ';
  const bool transport_failure = outcome.kind == FixKind::kCrash ||
                                 outcome.kind == FixKind::kTimeout ||
                                 outcome.kind == FixKind::kSandboxViolation;
  append_text(out, transport_failure ? std::string(to_string(outcome.kind)) + ": " + outcome.reason
                                     : outcome.reason);
  if (version >= 2) {
    out += ' ';
    append_uint(out, outcome.flags);
    out += ' ';
    append_uint(out, outcome.used_beacons);
  }
}

bool decode_fix(std::string_view payload, FixReply* out, std::string* reason) {
  TokenReader r(payload, "FIX");
  expect_name(r, "FIX");
  out->id = r.u64("id", UINT64_MAX);
  FixOutcome& fix = out->outcome;
  const std::string_view status = r.token("status");
  bool known = false;
  for (const auto& s : kStatusNames) {
    if (status == s.name) {
      fix.kind = s.kind;
      known = true;
    }
  }
  if (r.ok() && !known) {
    r.fail("status", "unknown status '" + std::string(status) + "'");
  }
  const bool has_position = r.u64("valid", 1) != 0;
  Vec3 pos_end_m;
  for (int axis = 0; axis < 3; ++axis) {
    pos_end_m[axis] = r.number("position");
  }
  // Kept as sent, finite or not: the ABI contract judges it (wire_client).
  fix.pos_end_m.reset();
  if (has_position) fix.pos_end_m = pos_end_m;
  const uint64_t num_cov = r.u64("num_covariance", 9);
  if (r.ok() && num_cov != 0 && num_cov != 9) {
    r.fail("num_covariance", "must be 0 or 9");
  }
  fix.covariance_m2.reset();
  if (r.ok() && num_cov == 9) {
    Eigen::Matrix3d cov;
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        cov(row, col) = r.number("covariance");
      }
    }
    fix.covariance_m2 = cov;
  }
  fix.reason = r.text("reason");
  fix.flags = 0;
  fix.used_beacons = 0;
  if (r.has_more()) {  // version 2
    fix.flags = static_cast<uint32_t>(r.u64("flags", UINT32_MAX));
    fix.used_beacons = static_cast<uint32_t>(r.u64("used_beacons", kAllBeacons));
  }
  return done(r, reason);
}

void encode_error(const ErrorReply& error, std::string* payload) {
  std::string& out = *payload;
  out = "ERROR ";
  append_text(out, error.code);
  out += ' ';
  append_text(out, error.text);
}

bool decode_error(std::string_view payload, ErrorReply* out, std::string* reason) {
  TokenReader r(payload, "ERROR");
  expect_name(r, "ERROR");
  out->code = r.text("code");
  out->text = r.text("text");
  return done(r, reason);
}

void encode_plan(const PlanHeader& plan, std::string* payload) {
  std::string& out = *payload;
  out = "PLAN ";
  append_number(out, plan.speed_mps);
  out += ' ';
  append_uint(out, plan.num_waypoints);
}

bool decode_plan(std::string_view payload, PlanHeader* out, std::string* reason) {
  TokenReader r(payload, "PLAN");
  expect_name(r, "PLAN");
  out->speed_mps = r.number("speed_mps");
  out->num_waypoints = static_cast<uint32_t>(r.u64("num_waypoints", kMaxWaypoints));
  return done(r, reason);
}

void encode_waypoint(const WaypointLine& waypoint, std::string* payload) {
  std::string& out = *payload;
  out = "WAYPOINT ";
  append_uint(out, waypoint.index);
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    append_number(out, waypoint.pos_end_m[axis]);
  }
}

bool decode_waypoint(std::string_view payload, WaypointLine* out, std::string* reason) {
  TokenReader r(payload, "WAYPOINT");
  expect_name(r, "WAYPOINT");
  out->index = static_cast<uint32_t>(r.u64("index", kMaxWaypoints - 1));
  out->pos_end_m.x() = r.number("x_m");
  out->pos_end_m.y() = r.number("y_m");
  out->pos_end_m.z() = r.number("z_m");
  return done(r, reason);
}

void encode_nav(const NavRequest& nav, std::string* payload) {
  std::string& out = *payload;
  out = "NAV ";
  append_uint(out, nav.id);
  out += ' ';
  append_number(out, nav.t_s);
  out += ' ';
  append_optional_number(out, nav.depth_m);
  out += ' ';
  append_number(out, nav.heading_deg);
  out += ' ';
  append_number(out, nav.speed_mps);
}

bool decode_nav(std::string_view payload, NavRequest* out, std::string* reason) {
  TokenReader r(payload, "NAV");
  expect_name(r, "NAV");
  out->id = r.u64("id", UINT64_MAX);
  out->t_s = r.number("t_s");
  out->depth_m = r.optional_number("depth_m");
  out->heading_deg = r.number("heading_deg");
  out->speed_mps = r.number("speed_mps");
  return done(r, reason);
}

void encode_helm(const HelmReply& helm, std::string* payload) {
  std::string& out = *payload;
  out = "HELM ";
  append_uint(out, helm.id);
  out += ' ';
  append_number(out, helm.heading_deg);
  out += ' ';
  append_number(out, helm.speed_mps);
  out += helm.done ? " DONE" : " RUN";
}

bool decode_helm(std::string_view payload, HelmReply* out, std::string* reason) {
  TokenReader r(payload, "HELM");
  expect_name(r, "HELM");
  out->id = r.u64("id", UINT64_MAX);
  out->heading_deg = r.number("heading_deg");
  if (r.ok() && !std::isfinite(out->heading_deg)) {
    r.fail("heading_deg", "the heading set-point must be a finite number of degrees");
  }
  out->speed_mps = r.number("speed_mps");
  if (r.ok() && !(std::isfinite(out->speed_mps) && out->speed_mps >= 0.0)) {
    r.fail("speed_mps", "the speed set-point must be a finite number >= 0 m/s");
  }
  const std::string_view state = r.token("state");
  if (r.ok() && state != "RUN" && state != "DONE") {
    r.fail("state", "expected RUN or DONE, got '" + std::string(state) + "'");
  }
  out->done = state == "DONE";
  return done(r, reason);
}

bool decode_as_named(std::string_view payload, std::string* reason) {
  switch (message_type(payload)) {
    case MessageType::kHello: {
      Hello m;
      return decode_hello(payload, &m, reason);
    }
    case MessageType::kConfig: {
      ConfigHeader m;
      return decode_config(payload, &m, reason);
    }
    case MessageType::kBeacon: {
      BeaconLine m;
      return decode_beacon(payload, &m, reason);
    }
    case MessageType::kOption: {
      OptionLine m;
      return decode_option(payload, &m, reason);
    }
    case MessageType::kReady: {
      ReadyReply m;
      return decode_ready(payload, &m, reason);
    }
    case MessageType::kPing: {
      PingRequest m;
      return decode_ping(payload, &m, reason);
    }
    case MessageType::kFix: {
      FixReply m;
      return decode_fix(payload, &m, reason);
    }
    case MessageType::kError: {
      ErrorReply m;
      return decode_error(payload, &m, reason);
    }
    case MessageType::kPlan: {
      PlanHeader m;
      return decode_plan(payload, &m, reason);
    }
    case MessageType::kWaypoint: {
      WaypointLine m;
      return decode_waypoint(payload, &m, reason);
    }
    case MessageType::kNav: {
      NavRequest m;
      return decode_nav(payload, &m, reason);
    }
    case MessageType::kHelm: {
      HelmReply m;
      return decode_helm(payload, &m, reason);
    }
    case MessageType::kReset:
    case MessageType::kBye:
      if (payload == "RESET" || payload == "BYE") return true;
      *reason = "RESET and BYE take no fields";
      return false;
    case MessageType::kUnknown:
      break;
  }
  *reason = "unknown message type '" + std::string(payload.substr(0, payload.find(' '))) + "'";
  return false;
}

}  // namespace lblcheck::wire
