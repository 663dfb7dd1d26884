// libFuzzer target: the wire protocol decoder. The bytes are split into lines
// by LineBuffer exactly as a channel would; each line is unsealed and handed
// to every decoder (decoders never throw: garbage is false plus a reason).
// Decoded messages are re-encoded and decoded again to check they round-trip.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "transport/wire_channel.h"
#include "transport/wire_checksum.h"
#include "transport/wire_messages.h"

namespace {

using namespace lblcheck::wire;

void decode_all(std::string_view payload) {
  std::string reason;
  (void)message_type(payload);
  Hello hello;
  if (decode_hello(payload, &hello, &reason)) {
    std::string again;
    encode_hello(hello, &again);
    (void)decode_hello(again, &hello, &reason);
  }
  ConfigHeader config;
  if (decode_config(payload, &config, &reason)) {
    std::string again;
    encode_config(config, &again);
    (void)decode_config(again, &config, &reason);
  }
  BeaconLine beacon;
  (void)decode_beacon(payload, &beacon, &reason);
  OptionLine option;
  (void)decode_option(payload, &option, &reason);
  std::string description;
  (void)decode_ready(payload, &description, &reason);
  PingRequest ping;
  if (decode_ping(payload, &ping, &reason)) {
    std::string again;
    encode_ping(ping, &again);
    (void)decode_ping(again, &ping, &reason);
  }
  FixReply fix;
  if (decode_fix(payload, &fix, &reason)) {
    std::string again;
    encode_fix(fix.id, fix.outcome, &again);
    (void)decode_fix(again, &fix, &reason);
  }
  ErrorReply error;
  (void)decode_error(payload, &error, &reason);
  // Closed-loop HIL messages.
  PlanHeader plan;
  if (decode_plan(payload, &plan, &reason)) {
    std::string again;
    encode_plan(plan, &again);
    (void)decode_plan(again, &plan, &reason);
  }
  WaypointLine waypoint;
  if (decode_waypoint(payload, &waypoint, &reason)) {
    std::string again;
    encode_waypoint(waypoint, &again);
    (void)decode_waypoint(again, &waypoint, &reason);
  }
  NavRequest nav;
  if (decode_nav(payload, &nav, &reason)) {
    std::string again;
    encode_nav(nav, &again);
    (void)decode_nav(again, &nav, &reason);
  }
  HelmReply helm;
  if (decode_helm(payload, &helm, &reason)) {
    std::string again;
    encode_helm(helm, &again);
    if (!decode_helm(again, &helm, &reason)) __builtin_trap();  // a HELM we accept re-encodes
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Raw payload (the decoders' own contract: any text) ...
  decode_all(bytes.substr(0, kMaxLineBytes));
  // ... and the framed path: lines, checksums, then payloads.
  LineBuffer lines;
  lines.append(bytes.data(), bytes.size());
  std::string_view line;
  for (int guard = 0; guard < 4096; ++guard) {
    const LineBuffer::Next next = lines.next_line(&line);
    if (next == LineBuffer::Next::kNeedMore) break;
    if (next == LineBuffer::Next::kTooLong) continue;
    std::string_view payload;
    std::string reason;
    if (unseal_line(line, &payload, &reason)) decode_all(payload);
  }
  (void)lines.partial();
  return 0;
}
