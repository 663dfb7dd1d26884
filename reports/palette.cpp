#include "reports/palette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace lblcheck::reports {
namespace {

// Tableau-10 order, then black and white for overlays on maps.
constexpr std::array<Rgb, kSeriesColourCount> kSeries = {{{31, 119, 180},
                                                          {255, 127, 14},
                                                          {44, 160, 44},
                                                          {214, 39, 40},
                                                          {148, 103, 189},
                                                          {140, 86, 75},
                                                          {227, 119, 194},
                                                          {127, 127, 127},
                                                          {188, 189, 34},
                                                          {23, 190, 207},
                                                          {0, 0, 0},
                                                          {255, 255, 255}}};

// Verdict colours first (see the header), then extra categories.
constexpr std::array<Rgb, 12> kCategorical = {{{46, 160, 67},
                                               {160, 160, 160},
                                               {245, 130, 32},
                                               {214, 39, 40},
                                               {128, 60, 170},
                                               {31, 100, 200},
                                               {140, 86, 75},
                                               {227, 119, 194},
                                               {188, 189, 34},
                                               {23, 190, 207},
                                               {255, 215, 0},
                                               {60, 60, 60}}};

// Anchors of matplotlib's viridis at t = 0, 0.1, ..., 1 (linear in between
// is indistinguishable from the full table at figure resolution).
constexpr std::array<Rgb, 11> kViridis = {{{68, 1, 84},
                                           {72, 36, 117},
                                           {65, 68, 135},
                                           {53, 95, 141},
                                           {42, 120, 142},
                                           {33, 145, 140},
                                           {34, 168, 132},
                                           {68, 191, 112},
                                           {122, 209, 81},
                                           {189, 223, 38},
                                           {253, 231, 37}}};

// ColorBrewer RdBu reversed (blue = negative, red = positive).
constexpr std::array<Rgb, 11> kDiverging = {{{5, 48, 97},
                                             {33, 102, 172},
                                             {67, 147, 195},
                                             {146, 197, 222},
                                             {209, 229, 240},
                                             {247, 247, 247},
                                             {253, 219, 199},
                                             {244, 165, 130},
                                             {214, 96, 77},
                                             {178, 24, 43},
                                             {103, 0, 31}}};

template <std::size_t N>
Rgb interpolate(const std::array<Rgb, N>& anchors, double t) {
  if (!(t > 0.0)) return anchors.front();  // also catches NaN
  if (t >= 1.0) return anchors.back();
  const double pos = t * static_cast<double>(N - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  const Rgb a = anchors[i], b = anchors[std::min(i + 1, N - 1)];
  auto mix = [f](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(u + f * (static_cast<double>(v) - u)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace

Rgb series_colour(int k) {
  return kSeries[static_cast<std::size_t>(std::max(k, 0)) % kSeries.size()];
}

Rgb categorical_colour(std::size_t k) {
  return kCategorical[k % kCategorical.size()];
}

Rgb sequential_colour(double t) {
  return interpolate(kViridis, t);
}

Rgb diverging_colour(double t) {
  return interpolate(kDiverging, t);
}

std::string to_hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

}  // namespace lblcheck::reports
