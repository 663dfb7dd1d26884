#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "sweep/cell_result.h"

namespace lblcheck::sweep {

std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

namespace {

bool parse_double(const std::string& text, double& out) {
  if (text == "nan") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

bool parse_int(const std::string& text, int64_t& out) {
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

constexpr size_t kFields = 12;

}  // namespace

std::string format_cell_record(const CellResult& c) {
  std::string line;
  line.reserve(160);
  line +=
      std::to_string(c.key.level) + ' ' + std::to_string(c.key.ix) + ' ' + std::to_string(c.key.iy);
  for (double v : {c.x_m, c.y_m}) line += ' ' + format_double(v);
  line += ' ';
  line += to_string(c.verdict);
  line += ' ';
  line += c.attribution == Attribution::kNone ? "-" : to_string(c.attribution);
  for (double v : {c.est_x_m, c.est_y_m, c.err_m, c.oracle_err_m, c.hdop}) {
    line += ' ' + format_double(v);
  }
  return line;
}

std::optional<CellResult> parse_cell_record(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string tok; in >> tok;) f.push_back(tok);
  if (f.size() != kFields) return std::nullopt;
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
