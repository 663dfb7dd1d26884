// Bellhop's ASCII arrivals file (.arr, run type 'A'): for every source depth
// and every receiver (depth x range) the eigen-rays Bellhop found, each with
// its amplitude, phase, complex delay, launch and arrival angles and bounce
// counts. Two variants are read (docs/bellhop.md "In"): the current one,
// which opens with '2D', and the older header-less one, which opens with the
// frequency and the three counts on one line. A '3D' (BELLHOP3D) file is
// refused. Tokens are read as a stream, as Fortran's list-directed output is
// (a compiler may wrap a long line), and every value keeps its line for the
// error that names it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lblcheck {

// One eigen-ray as Bellhop wrote it (units as in the file).
struct BellhopArrival {
  double amplitude = 0.0;           // |p| of the ray, pressure 1 at 1 m from the source
  double phase_deg = 0.0;           // boundary (and caustic) phase, degrees
  double delay_s = 0.0;             // travel time
  double delay_imag_s = 0.0;        // imaginary part of the delay (attenuation), <= 0
  double source_angle_deg = 0.0;    // declination at the source, positive downwards
  double receiver_angle_deg = 0.0;  // declination at the receiver
  int top_bounces = 0;
  int bottom_bounces = 0;
  std::size_t line = 0;  // the file line its amplitude is on, for messages
};

struct BellhopArrivals {
  std::string source;       // the file, for messages
  bool headerless = false;  // the older variant, without the '2D' line
  double frequency_hz = 0.0;
  std::vector<double> source_depths_m;    // as in the file (Bellhop writes metres)
  std::vector<double> receiver_depths_m;  // as in the file
  std::vector<double> receiver_ranges_m;  // as in the file (metres: Bellhop converts the .env's km)
  // receivers[(source * n_depths + depth) * n_ranges + range], file order.
  std::vector<std::vector<BellhopArrival>> receivers;

  const std::vector<BellhopArrival>& at(std::size_t source_index, std::size_t depth_index,
                                        std::size_t range_index) const {
    return receivers[(source_index * receiver_depths_m.size() + depth_index) *
                         receiver_ranges_m.size() +
                     range_index];
  }
};

// Bounds: a file beyond them is refused, naming the count; memory grows only
// with what the file holds.
inline constexpr long kMaxArrPositions = 100000;   // each of Nsz, Nrz, Nrr
inline constexpr long kMaxArrReceivers = 1000000;  // Nsz x Nrz x Nrr
inline constexpr long kMaxArrArrivals = 5000000;   // arrivals in the whole file
inline constexpr long kMaxArrBounces = 100000;     // per arrival and boundary
inline constexpr std::size_t kMaxArrFileBytes = 1ull << 30;

// Parses the text of an .arr file. Throws InputError("SOURCE:LINE", field,
// ...) naming the line and the field for a malformed file: a truncated one,
// a count that is not a count or is out of bounds, an arrival count above
// the source's maximum, a NaN or infinite value, a negative delay or one
// whose imaginary part would amplify, bounce counts that are not counts,
// repeated depths or ranges, data after the last receiver, a 3-D file.
BellhopArrivals parse_bellhop_arrivals(std::string_view text, const std::string& source);

// Reads and parses the file (InputError naming it when it cannot be read or
// is larger than kMaxArrFileBytes).
BellhopArrivals read_bellhop_arrivals(const std::filesystem::path& path);

}  // namespace lblcheck
