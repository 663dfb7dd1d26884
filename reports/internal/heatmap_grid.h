// The numbers behind a heatmap image (internal to the reports library, and
// pure, so it is tested without drawing): values checked, transformed to the
// colour coordinate, clamped to the colour range and, when the grid is finer
// than the screen, reduced to about one cell per pixel so a 1001 x 1001
// sweep renders in well under a second.
#pragma once

#include <string>
#include <vector>

#include "reports/plot.h"

namespace lblcheck::reports {

// Colour range in the colour coordinate (log10 of the value for log maps;
// category index for categorical maps).
struct ColourRange {
  double lo = 0.0, hi = 1.0;
};

struct ColourGrid {
  int nx = 0, ny = 0;
  std::vector<double> values;  // row-major [iy * nx + ix]; NaN = blank cell
  ColourRange range;
  bool clipped_low = false, clipped_high = false;  // values beyond the range were clamped
  bool any_blank = false;
};

// Throws InputError (naming `what`) for an empty grid, a value count other
// than nx * ny, a bad extent or colour range, or a categorical value that is
// not a category index. Log maps draw values <= 0 at the low end, +/-inf
// saturate, NaN is blank. Reduction keeps the worst value of each block:
// the largest (sequential, categorical: failing verdicts outrank PASS = 0)
// or the furthest from the middle (diverging), so a single bad cell stays
// visible in a million.
ColourGrid heatmap_colour_grid(const Heatmap& map, int max_cols, int max_rows,
                               const std::string& what);

}  // namespace lblcheck::reports
