// JSON results (summary.json, regions.json, fixes) written atomically and
// pretty-printed for diffing; read back with errors that name the file.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace lblcheck::reports {

// Pretty-printed (2-space indent) with a trailing newline. NaN and infinite
// numbers become null (JSON has no NaN); invalid UTF-8 in strings is
// replaced by U+FFFD instead of throwing.
std::string json_text(const nlohmann::json& value);

// Writes json_text(value) to `path` atomically.
void write_json(const std::filesystem::path& path, const nlohmann::json& value);

// Parses the file; throws InputError naming the path (and the byte offset
// of a syntax error) if it cannot be read or is not JSON.
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace lblcheck::reports
