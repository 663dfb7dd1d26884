// The `table:FILE` reply-time source: the paper's HIL set-up, where reply
// times come from a pre-computed table by bilinear interpolation
// (replies/bilinear.h) instead of from the acoustic model itself.
#pragma once

#include <filesystem>
#include <memory>

#include "replies/reply_source.h"
#include "replies/reply_table.h"

namespace lblcheck {

// A table is a horizontal slice: a vehicle further than this from the
// table's depth is outside the table (no reply), as it is off its edges.
inline constexpr double kTableDepthToleranceM = 0.5;

// Serves `table` (checked against `scenario` first: InputError naming what
// differs). Thread-safe: lookups only read the table.
std::unique_ptr<ReplySource> make_table_reply_source(ReplyTable table, const Scenario& scenario,
                                                     const std::string& where);

// Loads the table file (InputError naming file, line and column for a
// malformed one) and serves it.
std::unique_ptr<ReplySource> make_table_reply_source(const std::filesystem::path& csv_path,
                                                     const Scenario& scenario);

}  // namespace lblcheck
