// Reply-time tables as CSV: the header `x_m,y_m,beacon,time_s,arrival` on
// the first line and one row per node and beacon, so that csv readers
// (pandas, Python's csv) read the file as it is; how the table was made
// (beacons, sound speed, model, trigger level, spacing, grid) and its
// provenance are in the sidecar FILE.csv.json (docs/file-formats.md).
// Tables written before the sidecar carried that metadata in a leading
// `# key: value` comment block; they still read. Times are written with
// round-trip precision: a written table reads back bit-exact.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "replies/reply_table.h"
#include "reports/provenance.h"

namespace lblcheck {

// The CSV text: header row, then the rows.
std::string reply_table_to_csv(const ReplyTable& table);

// The sidecar's metadata (everything but the provenance): "scenario",
// "model", "trigger_level" (null for none), "sound_speed_mps", "spacing_m",
// "grid_x0_m" .. "grid_y1_m", "grid_nx", "grid_ny", "depth_m", "beacons"
// ([{"x_m", "y_m", "z_m", "id"}]).
nlohmann::json reply_table_metadata(const ReplyTable& table);

// Writes the table and its sidecar CSV_PATH.json atomically (a reader never
// sees half a table). Throws InputError naming the path when it cannot be
// written.
void write_reply_table(const ReplyTable& table, const std::filesystem::path& csv_path,
                       const reports::Provenance& provenance);

// Parses a table from its text (rows go through the fccp CSV reader) and
// its sidecar's JSON (`metadata`, the whole sidecar object), or, when
// `metadata` is null, from the old form whose text starts with the
// `# key: value` comment block. `source_name` names the file in messages.
// Any malformed input -- a bad number, a missing or extra column, an
// unknown arrival, a row off the grid, a beacon not in the metadata, a
// duplicate or missing entry -- throws InputError naming "source:line", the
// column and what is wrong. Never crashes or allocates beyond a small
// multiple of the text's size, whatever the bytes (a fuzz target calls it).
ReplyTable parse_reply_table(std::string_view text, const std::string& source_name,
                             const nlohmann::json* metadata = nullptr);

// Reads a table file: with its sidecar CSV_PATH.json when the file starts
// with its header row, alone when it starts with the old comment block.
// InputError naming the path if unreadable or the sidecar is missing.
ReplyTable load_reply_table(const std::filesystem::path& csv_path);

}  // namespace lblcheck
