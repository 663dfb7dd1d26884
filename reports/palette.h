// Colours shared by the figures and the HTML pages, so a page can show a
// legend in exactly the colours the PNG uses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace lblcheck::reports {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// Series colours (Series::colour): a colour-blind-friendly qualitative set.
// Named so callers can pick a colour without counting into the list.
namespace colour {
inline constexpr int kBlue = 0, kOrange = 1, kGreen = 2, kRed = 3, kPurple = 4, kBrown = 5,
                     kPink = 6, kGrey = 7, kOlive = 8, kCyan = 9, kBlack = 10, kWhite = 11;
}  // namespace colour
inline constexpr int kSeriesColourCount = 12;

// Series colour k (wraps around, negative k is taken as 0).
Rgb series_colour(int k);

// Categorical heatmap colour k, in the verdict order used by the sweep
// reports: 0 PASS green, 1 NO_FIX grey, 2 WRONG_FIX orange, 3 CRASH red,
// 4 TIMEOUT purple, 5 INVALID blue; then further distinct colours, wrapping.
Rgb categorical_colour(std::size_t k);

// Continuous colour maps sampled at t in [0, 1] (clamped): perceptually
// uniform viridis for magnitudes, blue-white-red for signed quantities.
Rgb sequential_colour(double t);
Rgb diverging_colour(double t);

// "#rrggbb", for CSS.
std::string to_hex(Rgb c);

}  // namespace lblcheck::reports
