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

// Decodes as Message; when that succeeds, re-encodes and decodes again: an
// accepted message must survive its own encoder.
template <typename Message, typename Decode, typename Encode>
void round_trip(std::string_view payload, Decode decode, Encode encode) {
  Message message;
  std::string reason;
  if (!decode(payload, &message, &reason)) return;
  std::string again;
  encode(message, &again);
  if (!decode(again, &message, &reason)) __builtin_trap();
}

void decode_all(std::string_view payload) {
  std::string reason;
  (void)message_type(payload);
  (void)decode_as_named(payload, &reason);
  round_trip<Hello>(payload, decode_hello, encode_hello);
  // Messages whose form depends on the version: either form decodes, and
  // re-encoding in either version must decode again.
  for (const uint32_t version : {kOldestProtocolVersion, kProtocolVersion}) {
    round_trip<ConfigHeader>(payload, decode_config,
                             [version](const ConfigHeader& config, std::string* out) {
                               encode_config(config, out, version);
                             });
    round_trip<ReadyReply>(
        payload,
        [](std::string_view p, ReadyReply* m, std::string* r) { return decode_ready(p, m, r); },
        [version](const ReadyReply& ready, std::string* out) {
          encode_ready(ready, out, version);
        });
    round_trip<FixReply>(payload, decode_fix, [version](const FixReply& fix, std::string* out) {
      encode_fix(fix.id, fix.outcome, out, version);
    });
    round_trip<BeaconLine>(payload, decode_beacon,
                           [version](const BeaconLine& beacon, std::string* out) {
                             encode_beacon(beacon, out, version);
                           });
  }
  round_trip<OptionLine>(payload, decode_option, encode_option);
  round_trip<PingRequest>(payload, decode_ping, encode_ping);
  round_trip<ErrorReply>(payload, decode_error, encode_error);
  round_trip<PlanHeader>(payload, decode_plan, encode_plan);
  round_trip<WaypointLine>(payload, decode_waypoint, encode_waypoint);
  round_trip<NavRequest>(payload, decode_nav, encode_nav);
  round_trip<HelmReply>(payload, decode_helm, encode_helm);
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
