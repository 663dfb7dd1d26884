// Reply-time tables as CSV: a leading comment block (`# key: value` lines:
// beacons, sound speed, model, trigger level, spacing, grid, lblcheck
// version) so that a table describes itself, then the header
// `x_m,y_m,beacon,time_s,arrival` and one row per node and beacon. Times
// are written with round-trip precision: a written table reads back bit-exact.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "replies/reply_table.h"

namespace lblcheck {

// The whole file as text.
std::string reply_table_to_csv(const ReplyTable& table);

// Writes the table atomically (a reader never sees half a table). Throws
// InputError naming the path when it cannot be written.
void write_reply_table(const ReplyTable& table, const std::filesystem::path& csv_path);

// Parses a table from its text (rows go through the fccp CSV reader).
// `source_name` names the file in messages. Any malformed input -- a bad
// number, a missing or extra column, an unknown arrival, a row off the
// grid, a beacon not in the comment block, a duplicate or missing entry --
// throws InputError naming "source:line", the column and what is wrong.
// Never crashes or allocates beyond a small multiple of the text's size,
// whatever the bytes (a fuzz target calls it).
ReplyTable parse_reply_table(std::string_view text, const std::string& source_name);

// Reads and parses a table file; InputError naming the path if unreadable.
ReplyTable load_reply_table(const std::filesystem::path& csv_path);

}  // namespace lblcheck
