#include "replies/bellhop_arrivals.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "reports/number_format.h"

namespace lblcheck {
namespace {

struct Token {
  std::string_view text;
  std::size_t line = 0;
};

// Whitespace-separated tokens with the line each starts on.
class TokenStream {
 public:
  TokenStream(std::string_view text, std::string source)
      : text_(text), source_(std::move(source)) {}

  std::optional<Token> next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return Token{text_.substr(start, pos_ - start), line_};
  }

  // The next token, or an error naming `field` at the end of the file.
  Token expect(const std::string& field, const std::string& what) {
    if (std::optional<Token> t = next()) return *t;
    throw InputError(where(last_line()), field,
                     "the file ends where " + what +
                         " was expected (truncated, or a count above says more than the file "
                         "holds)");
  }

  std::string where(std::size_t line) const { return source_ + ":" + std::to_string(line); }
  const std::string& source() const { return source_; }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  std::size_t last_line() const {
    // The line of the file's last character (a final newline ends it).
    std::size_t line = line_;
    if (!text_.empty() && text_.back() == '\n' && line > 1) --line;
    return line;
  }

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::string quoted(std::string_view s) {
  constexpr std::size_t kShown = 40;
  std::string out(s.substr(0, kShown));
  if (s.size() > kShown) out += "...";
  return "'" + out + "'";
}

// A Fortran real: also a D exponent (1.0D+00) and a leading '+'. nullopt
// when the token is no number at all; NaN and infinities are returned as
// such so that the caller can name them.
std::optional<double> to_number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.size() > 64) return std::nullopt;
  std::string buffer(s);
  std::replace_if(
      buffer.begin(), buffer.end(), [](char c) { return c == 'D' || c == 'd'; }, 'E');
  double value = 0.0;
  const auto [end, ec] = std::from_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (end != buffer.data() + buffer.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Beyond double: an overflow is not finite, an underflow is (nearly) 0.
    const double rounded = std::strtod(buffer.c_str(), nullptr);
    return std::isfinite(rounded) ? rounded : HUGE_VAL;
  }
  if (ec != std::errc()) return std::nullopt;
  return value;
}

// `line`, when given, is set to the value's line.
double read_real(TokenStream& in, const std::string& field, const std::string& what,
                 std::size_t* line = nullptr) {
  const Token t = in.expect(field, what);
  if (line != nullptr) *line = t.line;
  const std::optional<double> v = to_number(t.text);
  if (!v) {
    throw InputError(in.where(t.line), field,
                     "expected " + what + " (a number), found " + quoted(t.text));
  }
  if (!std::isfinite(*v)) {
    throw InputError(in.where(t.line), field,
                     what + " is " + quoted(t.text) + ": NaN and infinite values are refused");
  }
  return *v;
}

// A count in [lo, hi].
long read_count(TokenStream& in, const std::string& field, const std::string& what, long lo,
                long hi) {
  const Token t = in.expect(field, what);
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
  if (ec != std::errc() || end != t.text.data() + t.text.size()) {
    throw InputError(in.where(t.line), field,
                     "expected " + what + " (a whole number), found " + quoted(t.text) +
                         (to_number(t.text) ? ": a count above is wrong, or this is not a "
                                              "Bellhop .arr file"
                                            : ""));
  }
  if (v < lo || v > hi) {
    throw InputError(in.where(t.line), field,
                     what + " is " + std::to_string(v) + ", outside " + std::to_string(lo) +
                         " .. " + std::to_string(hi));
  }
  return static_cast<long>(v);
}

// `line` is set to the line of the first value, for the checks on the list.
std::vector<double> read_positions(TokenStream& in, long count, const std::string& name,
                                   const std::string& what, std::size_t& line) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  for (long i = 0; i < count; ++i) {
    std::size_t at = 0;
    out.push_back(read_real(in, name + "[" + std::to_string(i + 1) + "]",
                            what + " " + std::to_string(i + 1) + " of " + std::to_string(count),
                            &at));
    if (i == 0) line = at;
  }
  return out;
}

// Repeated values would make the receiver grid ambiguous (which one is the
// vehicle at?); Bellhop sorts and keeps them distinct itself.
void require_distinct(const std::vector<double>& values, const std::string& name,
                      const std::string& what, const std::string& where) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const auto twin = std::adjacent_find(sorted.begin(), sorted.end());
  if (twin != sorted.end()) {
    throw InputError(where, name,
                     what + " " + reports::format_round_trip(*twin) + " is given twice");
  }
}

void require_non_negative(const std::vector<double>& values, const std::string& name,
                          const std::string& what, const std::string& where) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] < 0.0) {
      throw InputError(where, name + "[" + std::to_string(i + 1) + "]",
                       what + " " + reports::format_round_trip(values[i]) + " is negative");
    }
  }
}

BellhopArrival read_arrival(TokenStream& in, const std::string& at) {
  BellhopArrival a;
  std::size_t line = 0;
  const auto real = [&](const char* field, const std::string& what) {
    return read_real(in, field, what + " of " + at, &line);
  };
  a.amplitude = real("amplitude", "the amplitude");
  a.line = line;
  a.phase_deg = real("phase_deg", "the phase (degrees)");
  a.delay_s = real("delay_s", "the delay (s)");
  if (a.delay_s < 0.0) {
    throw InputError(
        in.where(line), "delay_s",
        "the delay of " + at + " is negative (" + reports::format_round_trip(a.delay_s) + " s)");
  }
  a.delay_imag_s = real("delay_imag_s", "the delay's imaginary part (s)");
  if (a.delay_imag_s > 0.0) {
    // Bellhop's coherent sum is A exp(-i omega delay): a positive imaginary
    // part would make the ray grow with distance.
    throw InputError(in.where(line), "delay_imag_s",
                     "the delay's imaginary part of " + at + " is positive (" +
                         reports::format_round_trip(a.delay_imag_s) +
                         " s): attenuation makes it <= 0, a positive one would amplify");
  }
  a.source_angle_deg = real("source_angle_deg", "the source angle (degrees)");
  a.receiver_angle_deg = real("receiver_angle_deg", "the receiver angle (degrees)");
  a.top_bounces = static_cast<int>(
      read_count(in, "top_bounces", "the surface bounce count of " + at, 0, kMaxArrBounces));
  a.bottom_bounces = static_cast<int>(
      read_count(in, "bottom_bounces", "the bottom bounce count of " + at, 0, kMaxArrBounces));
  return a;
}

std::string receiver_name(std::size_t s, std::size_t ns, std::size_t z, std::size_t nz,
                          std::size_t r, std::size_t nr) {
  const auto of = [](std::size_t i, std::size_t n) {
    return std::to_string(i + 1) + " of " + std::to_string(n);
  };
  return "source depth " + of(s, ns) + ", receiver depth " + of(z, nz) + ", range " + of(r, nr);
}

}  // namespace

BellhopArrivals parse_bellhop_arrivals(std::string_view text, const std::string& source) {
  TokenStream in(text, source);
  BellhopArrivals out;
  out.source = source;

  const Token first = in.expect("flag", "the '2D' line (or the frequency, in the older form)");
  std::string flag(first.text);
  if (flag.size() >= 2 && (flag.front() == '\'' || flag.front() == '"') &&
      flag.back() == flag.front())
    flag = flag.substr(1, flag.size() - 2);
  long n_sources = 0, n_depths = 0, n_ranges = 0;
  std::size_t sz_line = 0, rz_line = 0, rr_line = 0;  // where each list starts
  const auto count = [&](const char* field, const char* what) {
    return read_count(in, field, what, 1, kMaxArrPositions);
  };
  if (flag == "3D") {
    throw InputError(in.where(first.line), "flag",
                     "a 3-D (BELLHOP3D) arrivals file: lblcheck reads the 2-D format (its water "
                     "is range-independent, symmetric about the source); run Bellhop, not "
                     "Bellhop3D");
  } else if (flag == "2D") {
    out.frequency_hz = read_real(in, "freq", "the frequency (Hz)");
    n_sources = count("Nsz", "the number of source depths");
    out.source_depths_m = read_positions(in, n_sources, "Sz", "source depth (m)", sz_line);
    n_depths = count("Nrz", "the number of receiver depths");
    out.receiver_depths_m = read_positions(in, n_depths, "Rz", "receiver depth (m)", rz_line);
    n_ranges = count("Nrr", "the number of receiver ranges");
    out.receiver_ranges_m = read_positions(in, n_ranges, "Rr", "receiver range (m)", rr_line);
  } else if (const std::optional<double> f = to_number(first.text)) {
    // The older form: "freq Nsz Nrz Nrr", then the three lists without counts.
    out.headerless = true;
    if (!std::isfinite(*f)) {
      throw InputError(
          in.where(first.line), "freq",
          "the frequency is " + quoted(first.text) + ": NaN and infinite values are refused");
    }
    out.frequency_hz = *f;
    n_sources = count("Nsz", "the number of source depths");
    n_depths = count("Nrz", "the number of receiver depths");
    n_ranges = count("Nrr", "the number of receiver ranges");
    out.source_depths_m = read_positions(in, n_sources, "Sz", "source depth (m)", sz_line);
    out.receiver_depths_m = read_positions(in, n_depths, "Rz", "receiver depth (m)", rz_line);
    out.receiver_ranges_m = read_positions(in, n_ranges, "Rr", "receiver range (m)", rr_line);
  } else {
    throw InputError(in.where(first.line), "flag",
                     "not a Bellhop ASCII arrivals file: it opens with " + quoted(first.text) +
                         ", not '2D' (nor with a frequency, as the older form does); a binary "
                         ".arr (run type 'a') is not read");
  }
  if (!(out.frequency_hz > 0.0)) {
    throw InputError(in.where(first.line), "freq", "the frequency must be > 0 Hz");
  }
  require_distinct(out.source_depths_m, "Sz", "source depth (m)", in.where(sz_line));
  require_distinct(out.receiver_depths_m, "Rz", "receiver depth (m)", in.where(rz_line));
  require_distinct(out.receiver_ranges_m, "Rr", "receiver range (m)", in.where(rr_line));
  require_non_negative(out.receiver_ranges_m, "Rr", "receiver range (m)", in.where(rr_line));
  const std::string header_where = in.where(first.line);

  const long receivers_per_source = n_depths * n_ranges;
  if (n_sources * receivers_per_source > kMaxArrReceivers) {
    throw InputError(header_where, "Nsz/Nrz/Nrr",
                     std::to_string(n_sources) + " x " + std::to_string(n_depths) + " x " +
                         std::to_string(n_ranges) + " receivers are more than the " +
                         std::to_string(kMaxArrReceivers) + " read");
  }
  // Grown as read, never sized from the counts: a short file claiming much
  // takes no more memory than it holds.
  long total = 0;
  for (long s = 0; s < n_sources; ++s) {
    const std::string source_at = "source depth " + std::to_string(s + 1);
    const long max_arrivals =
        read_count(in, "Narrmx", "the largest arrival count at " + source_at, 0, kMaxArrArrivals);
    for (long z = 0; z < n_depths; ++z) {
      for (long r = 0; r < n_ranges; ++r) {
        const std::string receiver =
            receiver_name(static_cast<std::size_t>(s), static_cast<std::size_t>(n_sources),
                          static_cast<std::size_t>(z), static_cast<std::size_t>(n_depths),
                          static_cast<std::size_t>(r), static_cast<std::size_t>(n_ranges));
        const long n = read_count(in, "Narr", "the arrival count at " + receiver, 0, max_arrivals);
        total += n;
        if (total > kMaxArrArrivals) {
          throw InputError(source, "Narr",
                           "more than " + std::to_string(kMaxArrArrivals) +
                               " arrivals in the file (at " + receiver + ")");
        }
        std::vector<BellhopArrival>& list = out.receivers.emplace_back();
        for (long k = 0; k < n; ++k) {
          list.push_back(read_arrival(in, "arrival " + std::to_string(k + 1) + " of " +
                                              std::to_string(n) + " at " + receiver));
        }
      }
    }
  }
  if (const std::optional<Token> extra = in.next()) {
    throw InputError(in.where(extra->line), "",
                     "data after the last receiver (" + quoted(extra->text) +
                         "): an arrival count above is smaller than the arrivals the file holds");
  }
  return out;
}

BellhopArrivals read_bellhop_arrivals(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name, "cannot read the arrivals file: " + ec.message());
  if (size > kMaxArrFileBytes) {
    throw InputError(
        name, "the arrivals file is " + std::to_string(size) + " bytes, more than the 1 GiB read");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(name, "cannot open the arrivals file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw InputError(name, "cannot read the arrivals file");
  return parse_bellhop_arrivals(text.str(), name);
}

}  // namespace lblcheck
