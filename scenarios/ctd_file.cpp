#include "scenarios/ctd_file.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "core/errors.h"
#include "core/fccp_csv.h"

namespace lblcheck {
namespace {

// The range check's latitude before the origin is known, as for inline casts.
constexpr double kCheckLatitudeDeg = 45.0;
constexpr const char* kColumns[] = {"depth_m", "temperature_c", "salinity_psu"};

using Reader = io::CSVReader<3, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                             io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>;

double finite_number(const char* text, const std::string& where, const char* column) {
  const std::string_view raw = text == nullptr ? std::string_view() : std::string_view(text);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(raw.data(), raw.data() + raw.size(), v);
  if (raw.empty() || ec != std::errc() || end != raw.data() + raw.size() || !std::isfinite(v))
    throw InputError(where, column,
                     "'" + std::string(raw.substr(0, 40)) + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<CtdSample> read_ctd_file(const std::filesystem::path& path,
                                     SoundSpeedEquation equation) {
  const std::string file = path.string();
  std::vector<CtdSample> cast;
  try {
    Reader reader(file);
    reader.read_header(io::ignore_extra_column, kColumns[0], kColumns[1], kColumns[2]);
    char *depth = nullptr, *temperature = nullptr, *salinity = nullptr;
    while (reader.read_row(depth, temperature, salinity)) {
      const std::string where = file + ":" + std::to_string(reader.get_file_line());
      CtdSample x;
      x.depth_m = finite_number(depth, where, kColumns[0]);
      x.temperature_c = finite_number(temperature, where, kColumns[1]);
      x.salinity_psu = finite_number(salinity, where, kColumns[2]);
      if (!cast.empty() && !(x.depth_m > cast.back().depth_m))
        throw InputError(where, kColumns[0],
                         "CTD depths must increase strictly from one row to the next");
      if (const auto why = ctd_sample_problem(x, equation, kCheckLatitudeDeg))
        throw InputError(where, "", *why);
      cast.push_back(x);
    }
  } catch (const io::error::base& e) {
    // fccp's messages name the file and line (or the missing column).
    throw InputError(file, "", std::string("unreadable CTD file: ") + e.what());
  }
  if (cast.empty())
    throw InputError(file, "",
                     "the CTD file has no samples (rows of " + std::string(kColumns[0]) + "," +
                         kColumns[1] + "," + kColumns[2] + ")");
  return cast;
}

}  // namespace lblcheck
