// The messages of the lblcheck wire protocol (docs/protocol.md) and their
// payload encoders/decoders. A payload is one line without its checksum
// (see wire_checksum.h). Decoders never throw: garbage gives false and a
// reason naming the message and the field.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/ping.h"
#include "lblcheck/estimator_abi.h"
#include "transport/estimator_client.h"

namespace lblcheck::wire {

// The newest protocol version spoken here, and the oldest still spoken (a
// version-1 peer gets the version-1 messages: no timing sigma in CONFIG, no
// capabilities in READY, no flags in FIX). docs/protocol.md, "Versions".
inline constexpr uint32_t kProtocolVersion = 3;
inline constexpr uint32_t kOldestProtocolVersion = 1;
// Longest message including "*XXXXXXXX\n"; a longer line is a protocol error.
inline constexpr size_t kMaxLineBytes = 4096;
inline constexpr uint32_t kMaxBeacons = LBLCHECK_MAX_BEACONS;
inline constexpr uint32_t kMaxOptions = LBLCHECK_MAX_OPTIONS;
inline constexpr uint32_t kMaxReplyChannel = 1u << 20;  // BEACON's reply_channel
// Most waypoints a PLAN may announce (a lawnmower over 1 km at 1 m lanes has 2000).
inline constexpr uint32_t kMaxWaypoints = 4096;

enum class MessageType {
  kHello,
  kConfig,
  kBeacon,
  kOption,
  kReady,
  kReset,
  kPing,
  kFix,
  kError,
  kBye,
  // Closed-loop HIL (vehicle software only): the mission plan, the vehicle's
  // sensors, and its actuator set-points.
  kPlan,
  kWaypoint,
  kNav,
  kHelm,
  kUnknown
};

// From the first token of a payload.
MessageType message_type(std::string_view payload);

struct Hello {
  uint32_t protocol_version = kProtocolVersion;
  uint32_t abi_version = LBLCHECK_ABI_VERSION;
  std::string role;  // "harness" or "estimator"
  std::string software;
  std::string software_version;
};

// CONFIG is followed by num_beacons BEACON and num_options OPTION messages.
struct ConfigHeader {
  uint64_t seed = 1;
  double sound_speed_mps = 0.0;
  double turnaround_s = 0.0;
  uint32_t num_beacons = 0;
  uint32_t num_options = 0;
  double timing_sigma_s = 0.0;  // version 2; 0 = not stated (and from a version-1 CONFIG)
  bool one_way = false;         // version 3: one-way ranging (ABI one_way_ranging)
};

// READY: the estimator is configured. Version 2 adds what it declared, as the
// ABI's raw values (both 0: nothing declared; see capabilities_from_bits).
struct ReadyReply {
  std::string description;
  uint32_t capabilities = 0;  // LBLCHECK_CAP_* bits
  uint32_t max_beacons = 0;   // 0: not declared
};

struct BeaconLine {
  uint32_t index = 0;  // 0-based, in config order
  Beacon beacon;
};

struct OptionLine {
  std::string key;
  std::string value;
};

struct PingRequest {
  uint64_t id = 0;
  Ping ping;
};

struct FixReply {
  uint64_t id = 0;
  // kind is one of kOk, kNoFix, kInvalidInput, kError; flags and
  // used_beacons travel in version 2 (0 from a version-1 FIX).
  FixOutcome outcome;
};

// PLAN is followed by num_waypoints WAYPOINT messages, like CONFIG.
struct PlanHeader {
  double speed_mps = 0.0;  // survey speed the plan is to be flown at
  uint32_t num_waypoints = 0;
};

struct WaypointLine {
  uint32_t index = 0;  // 0-based, in flying order; waypoint 0 is the start
  Vec3 pos_end_m = Vec3::Zero();
};

// What the vehicle's own sensors read at t_s: depth (absent when the depth
// sensor is not given), compass heading and speed through the water.
struct NavRequest {
  uint64_t id = 0;
  double t_s = 0.0;
  std::optional<double> depth_m;
  double heading_deg = 0.0;  // compass: 0 = north (+y), 90 = east (+x)
  double speed_mps = 0.0;
};

// The vehicle software's actuator set-points in answer to NAV.
struct HelmReply {
  uint64_t id = 0;
  double heading_deg = 0.0;  // compass set-point
  double speed_mps = 0.0;    // speed set-point (the vehicle model clamps it to its limits)
  bool done = false;         // the vehicle considers its plan flown ("DONE"), else "RUN"
};

struct ErrorReply {
  std::string
      code;  // version, checksum, too-long, syntax, sequence, input, setup, create, internal
  std::string text;
};

// Encoders clear *payload and write the message into it, in the form of
// protocol `version` where the versions differ (CONFIG, BEACON, READY, FIX).
// Decoders accept the forms of every version spoken (they differ only by
// trailing fields), so they need no version.
void encode_hello(const Hello& hello, std::string* payload);
void encode_config(const ConfigHeader& config, std::string* payload,
                   uint32_t version = kProtocolVersion);
// Version 3 adds the beacon's turnaround delay (its own, else the config's:
// pass the effective one) and reply channel.
void encode_beacon(const BeaconLine& beacon, std::string* payload,
                   uint32_t version = kProtocolVersion);
void encode_option(const OptionLine& option, std::string* payload);
// The version-1 form: a description only.
void encode_ready(std::string_view description, std::string* payload);
void encode_ready(const ReadyReply& ready, std::string* payload,
                  uint32_t version = kProtocolVersion);
void encode_ping(const PingRequest& ping, std::string* payload);
// kCrash and kTimeout outcomes travel as ERROR status, their kind named in the reason.
void encode_fix(uint64_t id, const FixOutcome& outcome, std::string* payload,
                uint32_t version = kProtocolVersion);
void encode_error(const ErrorReply& error, std::string* payload);
void encode_plan(const PlanHeader& plan, std::string* payload);
void encode_waypoint(const WaypointLine& waypoint, std::string* payload);
void encode_nav(const NavRequest& nav, std::string* payload);
void encode_helm(const HelmReply& helm, std::string* payload);
inline void encode_reset(std::string* payload) {
  *payload = "RESET";
}
inline void encode_bye(std::string* payload) {
  *payload = "BYE";
}

bool decode_hello(std::string_view payload, Hello* out, std::string* reason);
bool decode_config(std::string_view payload, ConfigHeader* out, std::string* reason);
bool decode_beacon(std::string_view payload, BeaconLine* out, std::string* reason);
bool decode_option(std::string_view payload, OptionLine* out, std::string* reason);
bool decode_ready(std::string_view payload, std::string* description, std::string* reason);
bool decode_ready(std::string_view payload, ReadyReply* out, std::string* reason);
bool decode_ping(std::string_view payload, PingRequest* out, std::string* reason);
bool decode_fix(std::string_view payload, FixReply* out, std::string* reason);
bool decode_error(std::string_view payload, ErrorReply* out, std::string* reason);
bool decode_plan(std::string_view payload, PlanHeader* out, std::string* reason);
bool decode_waypoint(std::string_view payload, WaypointLine* out, std::string* reason);
bool decode_nav(std::string_view payload, NavRequest* out, std::string* reason);
// Also refuses a non-finite set-point or a negative speed (the field is named).
bool decode_helm(std::string_view payload, HelmReply* out, std::string* reason);

// Decodes a payload as the message its first token names: false with a
// reason for an unknown type or a malformed message (docs, tests, fuzzing).
bool decode_as_named(std::string_view payload, std::string* reason);

}  // namespace lblcheck::wire
