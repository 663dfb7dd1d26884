#include <charconv>
#include <cmath>
#include <limits>

#include "sweep/cell_result.h"

namespace lblcheck::sweep {

void append_double(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

std::string format_double(double value) {
  std::string out;
  append_double(out, value);
  return out;
}

namespace {

bool parse_double(std::string_view text, double& out) {
  if (text == "nan") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

bool parse_int(std::string_view text, int64_t& out) {
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

void append_int(std::string& out, int64_t value) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

constexpr size_t kFields = 12;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

// Splits `line` at whitespace runs, as `istream >> string` does; false when
// it does not hold exactly kFields fields.
bool split_fields(std::string_view line, std::string_view (&f)[kFields]) {
  size_t n = 0;
  for (size_t i = 0; i < line.size();) {
    if (is_space(line[i])) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < line.size() && !is_space(line[end])) ++end;
    if (n == kFields) return false;
    f[n++] = line.substr(i, end - i);
    i = end;
  }
  return n == kFields;
}

}  // namespace

void append_cell_record(std::string& line, const CellResult& c) {
  append_int(line, c.key.level);
  line += ' ';
  append_int(line, c.key.ix);
  line += ' ';
  append_int(line, c.key.iy);
  for (double v : {c.x_m, c.y_m}) {
    line += ' ';
    append_double(line, v);
  }
  line += ' ';
  line += to_string(c.verdict);
  line += ' ';
  line += c.attribution == Attribution::kNone ? "-" : to_string(c.attribution);
  for (double v : {c.est_x_m, c.est_y_m, c.err_m, c.oracle_err_m, c.hdop}) {
    line += ' ';
    append_double(line, v);
  }
}

std::string format_cell_record(const CellResult& c) {
  std::string line;
  line.reserve(160);
  append_cell_record(line, c);
  return line;
}

std::optional<CellResult> parse_cell_record(std::string_view line) {
  std::string_view f[kFields];
  if (!split_fields(line, f)) return std::nullopt;
  CellResult c;
  int64_t level = 0;
  if (!parse_int(f[0], level) || level < 0 || level > 16) return std::nullopt;
  c.key.level = static_cast<int>(level);
  if (!parse_int(f[1], c.key.ix) || !parse_int(f[2], c.key.iy)) return std::nullopt;
  if (!parse_double(f[3], c.x_m) || !parse_double(f[4], c.y_m)) return std::nullopt;
  const auto verdict = parse_verdict(f[5]);
  const auto attribution =
      f[6] == "-" ? std::optional(Attribution::kNone) : parse_attribution(f[6]);
  if (!verdict || !attribution) return std::nullopt;
  c.verdict = *verdict;
  c.attribution = *attribution;
  double* targets[] = {&c.est_x_m, &c.est_y_m, &c.err_m, &c.oracle_err_m, &c.hdop};
  for (size_t i = 0; i < 5; ++i) {
    if (!parse_double(f[7 + i], *targets[i])) return std::nullopt;
  }
  return c;
}

}  // namespace lblcheck::sweep
