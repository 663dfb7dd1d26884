#include "reports/internal/heatmap_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/errors.h"
#include "core/nan.h"
#include "reports/internal/axis_range.h"

namespace lblcheck::reports {
namespace {

void check_shape(const Heatmap& map, const std::string& what) {
  if (map.nx <= 0 || map.ny <= 0)
    throw InputError(what, "heatmap needs at least one cell (nx = " + std::to_string(map.nx) +
                               ", ny = " + std::to_string(map.ny) + ")");
  const auto cells =
      static_cast<unsigned long long>(map.nx) * static_cast<unsigned long long>(map.ny);
  if (map.values.size() != cells)
    throw InputError(what, "heatmap has " + std::to_string(map.values.size()) + " values for a " +
                               std::to_string(map.nx) + " x " + std::to_string(map.ny) + " grid");
  if (!std::isfinite(map.x0) || !std::isfinite(map.x1) || !std::isfinite(map.y0) ||
      !std::isfinite(map.y1) || !(map.x0 < map.x1) || !(map.y0 < map.y1))
    throw InputError(what, "heatmap extent must be finite with x0 < x1 and y0 < y1");
  if (map.palette == Palette::kCategorical && map.category_labels.empty())
    throw InputError(what, "categorical heatmap needs category labels");
}

// Colour coordinate of one value before clamping (NaN = blank).
double colour_coordinate(const Heatmap& map, double v) {
  if (std::isnan(v)) return kNaN;
  if (!map.log_scale) return v;
  if (v <= 0) return -std::numeric_limits<double>::infinity();  // drawn at the low end
  return std::log10(v);
}

ColourRange continuous_range(const Heatmap& map, const std::vector<double>& coords,
                             const std::string& what) {
  std::optional<double> lo, hi;
  if (map.v_min) {
    if (map.log_scale && !(*map.v_min > 0))
      throw InputError(what, "log-scale heatmap needs v_min > 0");
    lo = colour_coordinate(map, *map.v_min);
  }
  if (map.v_max) {
    if (map.log_scale && !(*map.v_max > 0))
      throw InputError(what, "log-scale heatmap needs v_max > 0");
    hi = colour_coordinate(map, *map.v_max);
  }
  RangeAccumulator acc;
  for (const double c : coords) acc.add(c);  // skips NaN and infinities
  std::optional<AxisRange> data = acc.range();
  if (data && map.palette == Palette::kDiverging && !lo && !hi) {
    // Signed quantities: zero in the middle of the bar.
    const double m = std::max(std::abs(data->lo), std::abs(data->hi));
    data = AxisRange{-m, m};
  }
  const AxisRange r = resolve_range(data, lo, hi, 0.0, what);
  return {r.lo, r.hi};
}

// Reduction of one block of cells to the value that is drawn.
double reduce_block(const ColourGrid& fine, int x_from, int x_to, int y_from, int y_to,
                    bool furthest_from_middle, double middle) {
  double best = kNaN;
  for (int iy = y_from; iy < y_to; ++iy) {
    for (int ix = x_from; ix < x_to; ++ix) {
      const double v = fine.values[static_cast<std::size_t>(iy) * fine.nx + ix];
      if (std::isnan(v)) continue;
      if (std::isnan(best)) {
        best = v;
      } else if (furthest_from_middle ? std::abs(v - middle) > std::abs(best - middle) : v > best) {
        best = v;
      }
    }
  }
  return best;
}

ColourGrid reduce(ColourGrid fine, int max_cols, int max_rows, bool furthest_from_middle) {
  const int nx = std::clamp(max_cols, 1, fine.nx), ny = std::clamp(max_rows, 1, fine.ny);
  if (nx == fine.nx && ny == fine.ny) return fine;
  ColourGrid out;
  out.nx = nx;
  out.ny = ny;
  out.range = fine.range;
  out.clipped_low = fine.clipped_low;
  out.clipped_high = fine.clipped_high;
  out.any_blank = fine.any_blank;
  out.values.assign(static_cast<std::size_t>(nx) * ny, kNaN);
  const double middle = 0.5 * (fine.range.lo + fine.range.hi);
  // Block j covers fine cells [j * n / m, (j + 1) * n / m): every fine cell
  // in exactly one block, blocks differing by at most one cell.
  auto edge = [](int j, int n, int m) {
    return static_cast<int>(static_cast<long long>(j) * n / m);
  };
  for (int jy = 0; jy < ny; ++jy) {
    const int y_from = edge(jy, fine.ny, ny), y_to = edge(jy + 1, fine.ny, ny);
    for (int jx = 0; jx < nx; ++jx) {
      out.values[static_cast<std::size_t>(jy) * nx + jx] =
          reduce_block(fine, edge(jx, fine.nx, nx), edge(jx + 1, fine.nx, nx), y_from, y_to,
                       furthest_from_middle, middle);
    }
  }
  return out;
}

}  // namespace

ColourGrid heatmap_colour_grid(const Heatmap& map, int max_cols, int max_rows,
                               const std::string& what) {
  check_shape(map, what);
  ColourGrid grid;
  grid.nx = map.nx;
  grid.ny = map.ny;
  grid.values.resize(map.values.size());
  if (map.palette == Palette::kCategorical) {
    const auto n = static_cast<double>(map.category_labels.size());
    for (std::size_t i = 0; i < map.values.size(); ++i) {
      const double v = map.values[i];
      if (!std::isnan(v) && !(v >= 0 && v < n && v == std::floor(v)))
        throw InputError(what, "values[" + std::to_string(i) + "]",
                         "categorical value " + std::to_string(v) + " is not a category index 0.." +
                             std::to_string(map.category_labels.size() - 1));
      grid.values[i] = v;
      grid.any_blank = grid.any_blank || std::isnan(v);
    }
    grid.range = {0.0, n - 1.0};
    return reduce(std::move(grid), max_cols, max_rows, /*furthest_from_middle=*/false);
  }
  for (std::size_t i = 0; i < map.values.size(); ++i)
    grid.values[i] = colour_coordinate(map, map.values[i]);
  grid.range = continuous_range(map, grid.values, what);
  for (double& c : grid.values) {
    if (std::isnan(c)) {
      grid.any_blank = true;
    } else if (c < grid.range.lo) {
      c = grid.range.lo;
      grid.clipped_low = true;
    } else if (c > grid.range.hi) {
      c = grid.range.hi;
      grid.clipped_high = true;
    }
  }
  return reduce(std::move(grid), max_cols, max_rows, map.palette == Palette::kDiverging);
}

}  // namespace lblcheck::reports
