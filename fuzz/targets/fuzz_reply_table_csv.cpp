// libFuzzer target: reply-time table CSV text through parse_reply_table.
// Malformed text must be an InputError; a crash or another exception is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "replies/reply_table_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const lblcheck::ReplyTable table = lblcheck::parse_reply_table(text, "fuzz.csv");
    // A table that parsed (the old form with its comment block) must write
    // and read back in the current form: CSV and sidecar metadata.
    const nlohmann::json metadata = lblcheck::reply_table_metadata(table);
    (void)lblcheck::parse_reply_table(lblcheck::reply_table_to_csv(table), "fuzz-roundtrip.csv",
                                      &metadata);
  } catch (const lblcheck::InputError&) {
    // bad input, reported
  }
  return 0;
}
