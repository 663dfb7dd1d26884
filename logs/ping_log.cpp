// Reading ping logs: the header row is split here to learn which columns
// the log has (the fccp reader needs their names up front and drops the
// rest silently), then every row goes through the fccp CSV reader and each
// field is checked, so that a bad file is an InputError naming its line and
// column, never a crash.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "core/config_limits.h"
#include "core/errors.h"
#include "core/fccp_csv.h"
#include "logs/ping_log.h"

namespace lblcheck::logs {
namespace {

// Columns the reader is asked for: t_s, depth_m, heading_deg, speed_mps, a
// truth pair and one per beacon.
constexpr unsigned kReadColumns = 6 + kMaxConfigBeacons;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

bool is_blank_or_comment(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

struct Header {
  std::size_t line = 0;
  std::vector<std::string> names;
  int index(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  }
  bool has(const std::string& name) const { return index(name) >= 0; }
};

// The first line that is neither blank nor a comment, split at commas.
Header read_header_names(std::string_view text, const std::string& source) {
  Header h;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    ++h.line;
    const std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    if (is_blank_or_comment(line)) {
      continue;
    }
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = std::min(line.find(',', from), line.size());
      std::string_view name = trim(line.substr(from, comma - from));
      if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
        name = name.substr(1, name.size() - 2);
      }
      const std::string column(name);
      if (column.empty()) {
        throw InputError(source + ":" + std::to_string(h.line), "header",
                         "column " + std::to_string(h.names.size() + 1) +
                             " of the header row has no name; name every column");
      }
      if (h.has(column)) {
        throw InputError(source + ":" + std::to_string(h.line), column,
                         "column '" + column + "' appears twice in the header row");
      }
      h.names.push_back(column);
      if (comma == line.size()) {
        break;
      }
      from = comma + 1;
    }
    return h;
  }
  throw InputError(source, "header",
                   "the log is empty: it needs a header row (t_s, a reply-time column per "
                   "beacon, depth_m; see docs/log-format.md) and one row per ping");
}

// What each read column holds.
enum class Role { kTime, kDepth, kHeading, kSpeed, kTruthA, kTruthB, kReply };

struct Column {
  std::string name;
  Role role;
  std::size_t beacon = 0;  // kReply
  int header_index = 0;    // 0-based position in the header
};

std::string beacon_list(const Scenario& s) {
  std::string out;
  for (const Beacon& b : s.beacons) {
    out += (out.empty() ? "" : ", ") + b.id;
  }
  return out;
}

// Picks the reply column of every beacon: named by its id (`B1` or
// `twtt_B1_s`), or, in a file naming none, by position (`twtt_1_s`, the
// mission's pings.csv).
std::vector<std::string> reply_columns(const Header& h, const Scenario& s,
                                       const std::string& where) {
  std::vector<std::string> by_id(s.beacons.size());
  bool any_by_id = false;
  for (std::size_t b = 0; b < s.beacons.size(); ++b) {
    const std::string& id = s.beacons[b].id;
    const std::string& plain = id;
    std::string named = "twtt_";
    named += id;
    named += "_s";
    if (h.has(plain) && h.has(named)) {
      throw InputError(where, named,
                       "beacon '" + id + "' has two reply-time columns, '" + plain + "' and '" +
                           named + "'; keep one");
    }
    if (h.has(plain) || h.has(named)) {
      by_id[b] = h.has(plain) ? plain : named;
      any_by_id = true;
    }
  }
  std::vector<std::string> chosen(s.beacons.size());
  for (std::size_t b = 0; b < s.beacons.size(); ++b) {
    const std::string positional = "twtt_" + std::to_string(b + 1) + "_s";
    chosen[b] = any_by_id ? by_id[b] : (h.has(positional) ? positional : "");
    if (chosen[b].empty()) {
      throw InputError(where, "twtt_" + s.beacons[b].id + "_s",
                       "no reply-time column for beacon '" + s.beacons[b].id +
                           "'; add a column 'twtt_" + s.beacons[b].id +
                           "_s' (round-trip time, s; empty for no reply)");
    }
  }
  // A reply-time column naming no beacon is a log for another layout.
  for (const std::string& name : h.names) {
    if (name.size() > 7 && name.rfind("twtt_", 0) == 0 && name.substr(name.size() - 2) == "_s" &&
        std::find(chosen.begin(), chosen.end(), name) == chosen.end()) {
      const std::string id = name.substr(5, name.size() - 7);
      throw InputError(
          where, name,
          "column '" + name + "' is the reply time of beacon '" + id +
              "', which the scenario does not have (its beacons: " + beacon_list(s) +
              (any_by_id ? "" : "; by position, 1 to " + std::to_string(s.beacons.size())) +
              "); give the scenario the log was recorded with");
    }
  }
  return chosen;
}

// The truth columns, a pair or none.
std::pair<std::string, std::string> truth_columns(const Header& h, bool mission_form,
                                                  const std::string& where) {
  std::vector<std::pair<std::string, std::string>> pairs{
      {"x_m", "y_m"}, {"lat", "lon"}, {"lat_deg", "lon_deg"}};
  if (mission_form) {
    pairs.insert(pairs.begin(), {"true_x_m", "true_y_m"});
  }
  std::pair<std::string, std::string> found;
  for (const auto& [a, b] : pairs) {
    if (h.has(a) != h.has(b)) {
      throw InputError(where, h.has(a) ? b : a,
                       "truth column '" + (h.has(a) ? a : b) + "' without '" + (h.has(a) ? b : a) +
                           "'; give both or neither");
    }
    if (!h.has(a)) {
      continue;
    }
    if (!found.first.empty()) {
      throw InputError(where, a,
                       "two sets of truth columns (" + found.first + "," + found.second + " and " +
                           a + "," + b + "); keep one");
    }
    found = {a, b};
  }
  return found;
}

class RowChecker {
 public:
  RowChecker(const std::string& source, std::size_t line) : source_(source), line_(line) {}
  [[noreturn]] void fail(const Column& c, const std::string& message) const {
    throw InputError(
        source_ + ":" + std::to_string(line_) + ":" + std::to_string(c.header_index + 1), c.name,
        "column " + std::to_string(c.header_index + 1) + " (" + c.name + "): " + message);
  }
  // A finite number, or nothing for an empty field (or NaN, when allowed).
  std::optional<double> value(const Column& c, const char* text, bool nan_is_empty) const {
    const std::string_view raw = text == nullptr ? std::string_view() : trim(text);
    if (raw.empty()) {
      return std::nullopt;
    }
    double v = 0.0;
    const auto [end, ec] = std::from_chars(raw.data(), raw.data() + raw.size(), v);
    if (ec != std::errc() || end != raw.data() + raw.size()) {
      fail(c, "'" + std::string(raw.substr(0, 40)) + "' is not a number");
    }
    if (std::isnan(v) && nan_is_empty) {
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      fail(c, "'" + std::string(raw.substr(0, 40)) + "' is not finite");
    }
    return v;
  }

 private:
  const std::string& source_;
  std::size_t line_;
};

using Reader =
    io::CSVReader<kReadColumns, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                  io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>;

template <std::size_t... I>
void read_header(Reader& reader, const std::array<std::string, kReadColumns>& names,
                 std::index_sequence<I...>) {
  reader.read_header(io::ignore_extra_column | io::ignore_missing_column, names[I]...);
}

template <std::size_t... I>
bool read_row(Reader& reader, std::array<char*, kReadColumns>& fields, std::index_sequence<I...>) {
  fields.fill(nullptr);
  return reader.read_row(fields[I]...);
}

}  // namespace

PingLog parse_ping_log(std::string_view text, const std::string& source, const Scenario& scenario) {
  PingLog log;
  log.source = source;
  const Header header = read_header_names(text, source);
  const std::string where = source + ":" + std::to_string(header.line);
  log.mission_form = header.has("fix_kind") && header.has("true_x_m");
  if (!header.has("t_s")) {
    throw InputError(where, "t_s", "the header has no 't_s' column (ping time, s)");
  }
  if (!header.has("depth_m") && !(log.mission_form && scenario.mission)) {
    throw InputError(where, "depth_m",
                     "the header has no 'depth_m' column (the depth-sensor reading, m; empty "
                     "where there was none)");
  }
  if (scenario.beacons.size() > kMaxConfigBeacons) {
    throw InputError(scenario.source, "beacons", "too many beacons for a log");
  }
  std::vector<Column> columns;
  auto add = [&](const std::string& name, Role role, std::size_t beacon = 0) {
    columns.push_back({name, role, beacon, header.index(name)});
  };
  add("t_s", Role::kTime);
  if (header.has("depth_m")) {
    add("depth_m", Role::kDepth);
  }
  if (header.has("heading_deg")) {
    add("heading_deg", Role::kHeading);
  }
  if (header.has("speed_mps")) {
    add("speed_mps", Role::kSpeed);
  }
  const auto [truth_a, truth_b] = truth_columns(header, log.mission_form, where);
  const bool truth_geo = truth_a == "lat" || truth_a == "lat_deg";
  if (truth_geo && !scenario.origin) {
    throw InputError(where, truth_a,
                     "the truth is in latitude/longitude but the scenario has no origin; add "
                     "'origin: {lat_deg: ..., lon_deg: ...}' to it (docs/scenario-format.md)");
  }
  if (!truth_a.empty()) {
    add(truth_a, Role::kTruthA);
    add(truth_b, Role::kTruthB);
    log.truth_columns = truth_a + "," + truth_b;
  }
  log.reply_columns = reply_columns(header, scenario, where);
  for (std::size_t b = 0; b < log.reply_columns.size(); ++b) {
    add(log.reply_columns[b], Role::kReply, b);
  }
  for (const std::string& name : header.names) {
    if (std::none_of(columns.begin(), columns.end(),
                     [&](const Column& c) { return c.name == name; })) {
      log.ignored_columns.push_back(name);
    }
  }
  std::array<std::string, kReadColumns> names;
  for (unsigned i = 0; i < kReadColumns; ++i) {
    // Columns not asked for get names no header row can hold (a control
    // character), so the reader reports them missing, which it ignores.
    names[i] = i < columns.size() ? columns[i].name : std::string("\x01unused") + std::to_string(i);
  }
  const std::optional<GeoFrame> frame =
      truth_geo ? std::optional<GeoFrame>(GeoFrame(*scenario.origin)) : std::nullopt;
  const std::optional<double> mission_depth_m =
      scenario.mission ? std::optional<double>(scenario.mission->depth_m) : std::nullopt;
  std::size_t line = header.line;
  try {
    Reader reader(source, text.data(), text.data() + text.size());
    read_header(reader, names, std::make_index_sequence<kReadColumns>());
    std::array<char*, kReadColumns> fields{};
    while (read_row(reader, fields, std::make_index_sequence<kReadColumns>())) {
      line = reader.get_file_line();
      const RowChecker check(source, line);
      if (log.pings.size() >= kMaxLogPings) {
        throw InputError(source + ":" + std::to_string(line), "rows",
                         "more than " + std::to_string(kMaxLogPings) +
                             " pings; split the log into several files");
      }
      LoggedPing ping;
      ping.line = line;
      ping.twtt_s.assign(scenario.beacons.size(), std::nan(""));
      std::optional<double> truth_a_value, truth_b_value;
      const Column* truth_column = nullptr;
      for (std::size_t i = 0; i < columns.size(); ++i) {
        const Column& c = columns[i];
        switch (c.role) {
          case Role::kTime: {
            const std::optional<double> t = check.value(c, fields[i], false);
            if (!t) {
              check.fail(c, "empty; every ping needs its time (s)");
            }
            ping.t_s = *t;
            if (!log.pings.empty() && ping.t_s < log.pings.back().t_s) {
              check.fail(c, "time goes backwards (" + std::to_string(ping.t_s) + " s after " +
                                std::to_string(log.pings.back().t_s) + " s); sort the log by t_s");
            }
            break;
          }
          case Role::kDepth:
            ping.depth_m = check.value(c, fields[i], true);
            break;
          case Role::kHeading:
            ping.heading_deg = check.value(c, fields[i], true);
            break;
          case Role::kSpeed:
            ping.speed_mps = check.value(c, fields[i], true);
            break;
          case Role::kTruthA:
            truth_a_value = check.value(c, fields[i], true);
            truth_column = &c;
            break;
          case Role::kTruthB:
            truth_b_value = check.value(c, fields[i], true);
            break;
          case Role::kReply: {
            const std::optional<double> twtt = check.value(c, fields[i], true);
            if (twtt && *twtt < 0.0) {
              check.fail(c, "a negative reply time; write an empty field for no reply");
            }
            ping.twtt_s[c.beacon] = twtt.value_or(std::nan(""));
            break;
          }
        }
      }
      if (truth_a_value.has_value() != truth_b_value.has_value()) {
        check.fail(*truth_column, "one truth coordinate without the other on this row");
      }
      if (truth_a_value) {
        if (frame) {
          const LatLon p{*truth_a_value, *truth_b_value};
          if (const std::string why = lat_lon_problem(p); !why.empty()) {
            check.fail(*truth_column, why);
          }
          ping.truth_end_m = frame->to_local_m(p);
        } else {
          ping.truth_end_m = Eigen::Vector2d(*truth_a_value, *truth_b_value);
        }
      }
      if (log.mission_form && !header.has("depth_m")) {
        ping.depth_m = mission_depth_m;
      }
      log.pings.push_back(std::move(ping));
    }
  } catch (const io::error::base& e) {
    throw InputError(source + ":" + std::to_string(line + 1), "", std::string("CSV: ") + e.what());
  }
  if (log.pings.empty()) {
    throw InputError(source, "rows", "the log has a header row but no pings");
  }
  return log;
}

PingLog load_ping_log(const std::filesystem::path& path, const Scenario& scenario) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(), "no such log file (a CSV of pings, docs/log-format.md)");
  }
  constexpr std::uintmax_t kMaxLogBytes = 256u << 20;  // a million pings of 16 beacons fit
  if (std::filesystem::file_size(path, ec) > kMaxLogBytes) {
    throw InputError(path.string(), "the log is larger than 256 MiB; split it into several files");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), "cannot open the log for reading");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(path.string(), "cannot read the log");
  }
  return parse_ping_log(text.str(), path.string(), scenario);
}

}  // namespace lblcheck::logs
