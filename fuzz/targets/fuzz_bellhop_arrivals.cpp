// libFuzzer target: Bellhop ASCII arrivals text through parse_bellhop_arrivals,
// then each source depth's receiver grid looked up on and between receivers.
// Malformed text must be an InputError; a crash or another exception is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "replies/arrivals_grid.h"
#include "replies/bellhop_arrivals.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const lblcheck::BellhopArrivals file = lblcheck::parse_bellhop_arrivals(text, "fuzz.arr");
    for (std::size_t s = 0; s < file.source_depths_m.size() && s < 4; ++s) {
      const lblcheck::ArrivalsGrid grid(file, s);
      const double r0 = file.receiver_ranges_m.front(), r1 = file.receiver_ranges_m.back();
      const double z0 = file.receiver_depths_m.front(), z1 = file.receiver_depths_m.back();
      for (const double f : {0.0, 0.37, 0.5, 1.0})
        (void)grid.at(r0 + f * (r1 - r0), z0 + f * (z1 - z0), 1500.0 * (1.0 + f));
    }
  } catch (const lblcheck::InputError&) {
    // bad input, reported
  }
  return 0;
}
