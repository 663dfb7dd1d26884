// Reading reply-time tables: the metadata from the sidecar JSON (or, in a
// table of the old form, from the leading comment block, by hand), the rows
// with the fccp CSV reader, every field checked so that a bad file is an
// InputError naming its line and column, never a crash.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/fccp_csv.h"
#include "replies/reply_table_csv.h"
#include "reports/json_io.h"
#include "reports/number_format.h"
#include "reports/provenance.h"

namespace lblcheck {
namespace {

// Line 0: a value of the sidecar JSON, named by the file alone.
std::string at_line(const std::string& source, std::size_t line) {
  return line == 0 ? source : source + ":" + std::to_string(line);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// Whole-field finite double, or nothing (no locale, no partial parse).
bool to_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

bool to_int(std::string_view s, long long& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

// The metadata as the old comment block spelled it: text values, each with
// the line it came from (0 in a sidecar).
struct Metadata {
  std::map<std::string, std::pair<std::string, std::size_t>> values;  // key -> (value, line)
  std::vector<std::pair<std::string, std::size_t>> beacons;           // (value, line)
  std::size_t lines = 0;                                              // lines of the block
  std::string where;  // where a missing key was looked for, for messages
};

// The leading `# key: value` lines; other comment lines are prose.
Metadata read_metadata(std::string_view text, const std::string& source) {
  Metadata meta;
  meta.where = "the table's leading comment block ('# KEY: VALUE' lines)";
  std::size_t pos = 0;
  while (pos < text.size() && text[pos] == '#') {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    ++meta.lines;
    const std::string_view body = trim(text.substr(pos + 1, eol - pos - 1));
    const std::size_t colon = body.find(':');
    if (colon != std::string_view::npos) {
      const std::string key(trim(body.substr(0, colon)));
      const std::string value(trim(body.substr(colon + 1)));
      if (key == "beacon") {
        meta.beacons.emplace_back(value, meta.lines);
      } else if (key.find(' ') == std::string::npos) {
        if (meta.values.count(key))
          throw InputError(at_line(source, meta.lines), key, "given twice in the comment block");
        meta.values[key] = {value, meta.lines};
      }
    }
    pos = eol + 1;
  }
  return meta;
}

std::string json_scalar_text(const nlohmann::json& v, const std::string& source,
                             const std::string& key) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return reports::format_round_trip(v.get<double>());
  if (v.is_null()) return "none";
  throw InputError(source, key, "expected a number or a string, got " + v.dump());
}

// The sidecar's object as the comment block's values, so that one set of
// checks judges both forms.
Metadata metadata_of_json(const nlohmann::json& j, const std::string& source) {
  Metadata meta;
  meta.where = "the table's sidecar " + source;
  if (!j.is_object()) throw InputError(source, "", "the sidecar is not a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key == "beacons") {
      if (!value.is_array()) throw InputError(source, "beacons", "expected an array");
      for (const nlohmann::json& b : value) {
        if (!b.is_object() || !b.contains("id") || !b.contains("x_m") || !b.contains("y_m") ||
            !b.contains("z_m"))
          throw InputError(source, "beacons",
                           "each beacon is {\"x_m\", \"y_m\", \"z_m\", \"id\"}, got " + b.dump());
        meta.beacons.emplace_back(json_scalar_text(b["x_m"], source, "beacons.x_m") + " " +
                                      json_scalar_text(b["y_m"], source, "beacons.y_m") + " " +
                                      json_scalar_text(b["z_m"], source, "beacons.z_m") + " " +
                                      json_scalar_text(b["id"], source, "beacons.id"),
                                  0);
      }
    } else if (key == reports::kProvenanceKey) {
      if (value.is_object() && value.contains("lblcheck_version") &&
          value["lblcheck_version"].is_string())
        meta.values["lblcheck_version"] = {value["lblcheck_version"].get<std::string>(), 0};
    } else if (value.is_primitive()) {
      meta.values[key] = {json_scalar_text(value, source, key), 0};
    }
  }
  return meta;
}

const std::pair<std::string, std::size_t>& required(const Metadata& meta, const std::string& key,
                                                    const std::string& source) {
  const auto it = meta.values.find(key);
  if (it == meta.values.end())
    throw InputError(source, key, "missing '" + key + "' in " + meta.where);
  return it->second;
}

double meta_double(const Metadata& meta, const std::string& key, const std::string& source) {
  const auto& [value, line] = required(meta, key, source);
  double v = 0.0;
  if (!to_double(value, v))
    throw InputError(at_line(source, line), key, "'" + value + "' is not a finite number");
  return v;
}

int meta_count(const Metadata& meta, const std::string& key, const std::string& source) {
  const auto& [value, line] = required(meta, key, source);
  long long v = 0;
  if (!to_int(value, v) || v < 2 || v > 10'000'000)
    throw InputError(at_line(source, line), key,
                     "'" + value + "' is not a node count (an integer 2 .. 10000000)");
  return static_cast<int>(v);
}

Beacon parse_beacon(const std::string& value, std::size_t line, const std::string& source) {
  // "x_m y_m z_m ID"
  Beacon b;
  std::string_view rest = value;
  for (int k = 0; k < 3; ++k) {
    rest = trim(rest);
    const std::size_t blank = rest.find_first_of(" \t");
    double v = 0.0;
    if (blank == std::string_view::npos || !to_double(rest.substr(0, blank), v))
      throw InputError(at_line(source, line), "beacon",
                       "expected 'x_m y_m z_m ID' with finite numbers, got '" + value + "'");
    b.pos_end_m[k] = v;
    rest.remove_prefix(blank);
  }
  b.id = std::string(trim(rest));
  if (b.id.empty())
    throw InputError(at_line(source, line), "beacon", "beacon without an id: '" + value + "'");
  return b;
}

void read_header_block(const Metadata& meta, const std::string& source, ReplyTable& table) {
  table.lblcheck_version = meta.values.count("lblcheck_version")
                               ? meta.values.at("lblcheck_version").first
                               : std::string("unknown");
  table.scenario_name =
      meta.values.count("scenario") ? meta.values.at("scenario").first : std::string();
  table.model = required(meta, "model", source).first;
  const auto& [level_text, level_line] = required(meta, "trigger_level", source);
  if (level_text == "none") {
    table.trigger_level = std::nan("");
  } else if (!to_double(level_text, table.trigger_level) || table.trigger_level <= 0.0) {
    throw InputError(at_line(source, level_line), "trigger_level",
                     "'" + level_text + "' is neither 'none' nor a number of volts > 0");
  }
  table.sound_speed_mps = meta_double(meta, "sound_speed_mps", source);
  if (table.sound_speed_mps <= 0.0) throw InputError(source, "sound_speed_mps", "must be > 0");
  table.spacing_m = meta_double(meta, "spacing_m", source);
  TableGrid& g = table.grid;
  g.x0_m = meta_double(meta, "grid_x0_m", source);
  g.y0_m = meta_double(meta, "grid_y0_m", source);
  g.x1_m = meta_double(meta, "grid_x1_m", source);
  g.y1_m = meta_double(meta, "grid_y1_m", source);
  g.depth_m = meta_double(meta, "depth_m", source);
  g.nx = meta_count(meta, "grid_nx", source);
  g.ny = meta_count(meta, "grid_ny", source);
  if (!(g.x1_m > g.x0_m) || !(g.y1_m > g.y0_m))
    throw InputError(source, "grid_x1_m", "the grid needs x1 > x0 and y1 > y0");
  const double tol = 1e-6 * table.spacing_m;
  if (!(table.spacing_m > 0.0) || std::abs(g.dx_m() - table.spacing_m) > tol ||
      std::abs(g.dy_m() - table.spacing_m) > tol)
    throw InputError(
        at_line(source, meta.values.at("spacing_m").second), "spacing_m",
        "spacing " + reports::format_round_trip(table.spacing_m) + " m does not match the grid (" +
            std::to_string(g.nx) + " x " + std::to_string(g.ny) + " nodes over " +
            reports::format_round_trip(g.x0_m) + ".." + reports::format_round_trip(g.x1_m) + " x " +
            reports::format_round_trip(g.y0_m) + ".." + reports::format_round_trip(g.y1_m) + " m)");
  if (meta.beacons.empty()) throw InputError(source, "beacon", "no beacon in " + meta.where);
  for (const auto& [value, line] : meta.beacons) {
    Beacon b = parse_beacon(value, line, source);
    for (const Beacon& other : table.beacons)
      if (other.id == b.id)
        throw InputError(at_line(source, line), "beacon", "beacon id '" + b.id + "' given twice");
    table.beacons.push_back(std::move(b));
  }
}

// Node index of a coordinate written for the grid, or -1 when it is off it.
int node_of(double v, double from_m, double step_m, int count) {
  const double k = std::round((v - from_m) / step_m);
  if (!(k >= 0.0) || k > count - 1) return -1;
  return std::abs(from_m + k * step_m - v) <= 1e-6 * std::max(1.0, step_m) ? static_cast<int>(k)
                                                                           : -1;
}

[[noreturn]] void bad_field(const std::string& source, unsigned line, int column, const char* name,
                            const std::string& message) {
  throw InputError(at_line(source, line) + ":" + std::to_string(column), name,
                   "column " + std::to_string(column) + " (" + name + "): " + message);
}

using Reader = io::CSVReader<5, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                             io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>;

}  // namespace

ReplyTable parse_reply_table(std::string_view text, const std::string& source_name,
                             const nlohmann::json* metadata) {
  ReplyTable table;
  const std::string meta_source =
      metadata != nullptr ? reports::csv_sidecar_path(source_name).string() : source_name;
  const Metadata meta = metadata != nullptr ? metadata_of_json(*metadata, meta_source)
                                            : read_metadata(text, source_name);
  read_header_block(meta, meta_source, table);
  const std::size_t n_beacons = table.beacons.size();
  if (table.grid.nodes() > kMaxTableEntries || n_beacons > kMaxTableEntries)
    throw InputError(source_name, "grid_nx",
                     "the metadata declares " + std::to_string(table.grid.nx) + " x " +
                         std::to_string(table.grid.ny) + " nodes, too many for a table");
  const std::size_t entries = table.grid.nodes() * n_beacons;  // < 2.5e15: no overflow
  // One row per entry: a declared size far beyond the text's line count is
  // a lie, refused before anything that size is allocated (a truncated file
  // is let through, to be reported by its first missing entry).
  const std::size_t lines =
      static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  if (entries > lines + 1'000'000 || entries > kMaxTableEntries)
    throw InputError(source_name, "grid_nx",
                     "the metadata declares " + std::to_string(table.grid.nx) + " x " +
                         std::to_string(table.grid.ny) + " nodes x " + std::to_string(n_beacons) +
                         " beacons = " + std::to_string(entries) + " entries, but the file has " +
                         std::to_string(lines) + " lines");
  table.entries.assign(entries, BeaconReply{});
  std::vector<char> seen(entries, 0);
  std::size_t filled = 0;
  try {
    Reader reader(source_name, text.data(), text.data() + text.size());
    reader.read_header(io::ignore_no_column, "x_m", "y_m", "beacon", "time_s", "arrival");
    char *x_text = nullptr, *y_text = nullptr, *beacon_text = nullptr, *time_text = nullptr,
         *arrival_text = nullptr;
    while (reader.read_row(x_text, y_text, beacon_text, time_text, arrival_text)) {
      const unsigned line = reader.get_file_line();
      double x = 0.0, y = 0.0;
      if (!to_double(x_text, x)) bad_field(source_name, line, 1, "x_m", "not a finite number");
      if (!to_double(y_text, y)) bad_field(source_name, line, 2, "y_m", "not a finite number");
      const int ix = node_of(x, table.grid.x0_m, table.grid.dx_m(), table.grid.nx);
      if (ix < 0)
        bad_field(source_name, line, 1, "x_m",
                  reports::format_round_trip(x) + " is not a node of the table's grid (" +
                      reports::format_round_trip(table.grid.x0_m) + ".." +
                      reports::format_round_trip(table.grid.x1_m) + " m every " +
                      reports::format_round_trip(table.spacing_m) + " m)");
      const int iy = node_of(y, table.grid.y0_m, table.grid.dy_m(), table.grid.ny);
      if (iy < 0)
        bad_field(source_name, line, 2, "y_m",
                  reports::format_round_trip(y) + " is not a node of the table's grid (" +
                      reports::format_round_trip(table.grid.y0_m) + ".." +
                      reports::format_round_trip(table.grid.y1_m) + " m every " +
                      reports::format_round_trip(table.spacing_m) + " m)");
      const std::string id = beacon_text;
      std::size_t b = 0;
      while (b < n_beacons && table.beacons[b].id != id) ++b;
      if (b == n_beacons)
        bad_field(source_name, line, 3, "beacon",
                  "'" + id + "' is not a beacon of the table's metadata");
      BeaconReply reply;
      const std::string_view arrival = arrival_text;
      long long bounces = 0;
      if (arrival == "none") {
        reply.replied = false;
      } else if (arrival == "direct") {
        reply.replied = true;
      } else if (arrival.substr(0, 7) == "bounce:" && to_int(arrival.substr(7), bounces) &&
                 bounces >= 1 && bounces <= 100000) {
        reply.replied = true;
        reply.bounces = static_cast<int>(bounces);
      } else {
        bad_field(source_name, line, 5, "arrival",
                  "'" + std::string(arrival) + "' is not direct, bounce:K (K >= 1) or none");
      }
      const std::string_view time = time_text;
      if (!reply.replied && !time.empty())
        bad_field(source_name, line, 4, "time_s", "must be empty when arrival is none");
      if (reply.replied && (!to_double(time, reply.one_way_s) || reply.one_way_s < 0.0))
        bad_field(source_name, line, 4, "time_s",
                  "'" + std::string(time) + "' is not a finite time >= 0 (seconds)");
      const std::size_t index = table.index(ix, iy, b);
      if (seen[index])
        bad_field(source_name, line, 1, "x_m",
                  "second row for node (" + reports::format_round_trip(x) + ", " +
                      reports::format_round_trip(y) + ") and beacon " + id);
      seen[index] = 1;
      table.entries[index] = reply;
      ++filled;
    }
  } catch (const io::error::base& e) {
    throw InputError(source_name, std::string("CSV: ") + e.what());
  }
  if (filled != entries) {
    const std::size_t missing =
        static_cast<std::size_t>(std::find(seen.begin(), seen.end(), 0) - seen.begin());
    const std::size_t node = missing / n_beacons;
    const int ix = static_cast<int>(node / static_cast<std::size_t>(table.grid.ny));
    const int iy = static_cast<int>(node % static_cast<std::size_t>(table.grid.ny));
    throw InputError(source_name, "rows",
                     std::to_string(entries - filled) + " entries missing, the first at x_m " +
                         reports::format_round_trip(table.grid.x_m(ix)) + ", y_m " +
                         reports::format_round_trip(table.grid.y_m(iy)) + ", beacon " +
                         table.beacons[missing % n_beacons].id);
  }
  return table;
}

ReplyTable load_reply_table(const std::filesystem::path& csv_path) {
  std::error_code ec;
  if (std::filesystem::exists(csv_path, ec) && !std::filesystem::is_regular_file(csv_path, ec)) {
    throw InputError(csv_path.string(),
                     "not a file: give a reply-time table written by `lblcheck table`");
  }
  std::ifstream in(csv_path, std::ios::binary);
  if (!in) throw InputError(csv_path.string(), "cannot open the reply-time table for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(csv_path.string(), "cannot read the reply-time table");
  const std::string body = text.str();
  if (body.starts_with("#")) return parse_reply_table(body, csv_path.string());  // the old form
  const std::filesystem::path sidecar = reports::csv_sidecar_path(csv_path);
  if (!std::filesystem::exists(sidecar, ec))
    throw InputError(csv_path.string(),
                     "no metadata: the table's sidecar " + sidecar.string() +
                         " is missing (lblcheck table writes both; keep them together)");
  const nlohmann::json metadata = reports::read_json(sidecar);
  return parse_reply_table(body, csv_path.string(), &metadata);
}

}  // namespace lblcheck
