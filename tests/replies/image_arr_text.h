// Bellhop ASCII arrivals files written for flat-bottom isovelocity water
// from the image method's closed form (not from acoustics/image_method), so
// that the arr: source can be checked against the image source on the same
// geometry. For every m >= 0 the four image families: vertical extents
// 2mD + zr - zs (m surface, m bottom bounces; bottom first when m > 0),
// 2mD + zr + zs (m + 1 surface, m bottom), 2(m+1)D - zr - zs (m surface,
// m + 1 bottom), 2(m+1)D - zr + zs (m + 1 each, surface first); amplitude
// Rs^ns Rb^nb / R, written as Bellhop does: |A| and a phase of 180 degrees
// per sign change.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace lblcheck::test_support {

struct ImageWater {
  double depth_m = 20.0;
  double c_mps = 1500.0;
  double surface_reflection = -1.0;
  double bottom_reflection = 1.0;
  int max_bounces = 10;
  double frequency_hz = 12000.0;
};

struct ArrLine {
  double amplitude, phase_deg, delay_s, source_angle_deg;
  int top, bottom;
};

inline std::vector<ArrLine> image_rays(const ImageWater& w, double zs, double zr, double r) {
  std::vector<ArrLine> out;
  const double D = w.depth_m;
  for (int m = 0; 2 * m <= w.max_bounces; ++m) {
    struct Family {
      double h;
      int ns, nb;
      double down;  // launch direction: +1 down, -1 up
    };
    const Family families[] = {
        {2 * m * D + zr - zs, m, m, m > 0 ? 1.0 : (zr >= zs ? 1.0 : -1.0)},
        {2 * m * D + zr + zs, m + 1, m, -1.0},
        {2 * (m + 1) * D - zr - zs, m, m + 1, 1.0},
        {2 * (m + 1) * D - zr + zs, m + 1, m + 1, -1.0},
    };
    for (const Family& f : families) {
      if (f.ns + f.nb > w.max_bounces) continue;
      const double R = std::hypot(r, f.h);
      const double B = std::pow(w.surface_reflection, f.ns) * std::pow(w.bottom_reflection, f.nb);
      const double angle = f.ns + f.nb == 0
                               ? std::atan2(zr - zs, r) * 180.0 / std::numbers::pi
                               : f.down * std::atan2(std::abs(f.h), r) * 180.0 / std::numbers::pi;
      out.push_back({std::abs(B) / R, B < 0 ? 180.0 : 0.0, R / w.c_mps, angle, f.ns, f.nb});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const ArrLine& a, const ArrLine& b) { return a.delay_s < b.delay_s; });
  return out;
}

inline std::string g17(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// The whole file: '2D' form, or the older header-less one.
inline std::string image_arr_text(const ImageWater& w, const std::vector<double>& source_depths,
                                  const std::vector<double>& receiver_depths,
                                  const std::vector<double>& ranges, bool headerless = false) {
  const auto list = [](const std::vector<double>& v) {
    std::string s;
    for (const double x : v) s += "  " + g17(x);
    return s;
  };
  std::string t;
  if (headerless) {
    t += " " + g17(w.frequency_hz) + " " + std::to_string(source_depths.size()) + " " +
         std::to_string(receiver_depths.size()) + " " + std::to_string(ranges.size()) + "\n";
    t += list(source_depths) + "\n" + list(receiver_depths) + "\n" + list(ranges) + "\n";
  } else {
    t += "'2D'\n " + g17(w.frequency_hz) + "\n";
    t += " " + std::to_string(source_depths.size()) + list(source_depths) + "\n";
    t += " " + std::to_string(receiver_depths.size()) + list(receiver_depths) + "\n";
    t += " " + std::to_string(ranges.size()) + list(ranges) + "\n";
  }
  for (const double zs : source_depths) {
    std::vector<std::vector<ArrLine>> all;
    std::size_t most = 0;
    for (const double zr : receiver_depths)
      for (const double r : ranges) {
        all.push_back(image_rays(w, zs, zr, r));
        most = std::max(most, all.back().size());
      }
    t += " " + std::to_string(most) + "\n";
    for (const auto& rays : all) {
      t += " " + std::to_string(rays.size()) + "\n";
      for (const ArrLine& a : rays) {
        t += "  " + g17(a.amplitude) + "  " + g17(a.phase_deg) + "  " + g17(a.delay_s) + "  0.0  " +
             g17(a.source_angle_deg) + "  " + g17(-a.source_angle_deg) + "  " +
             std::to_string(a.top) + "  " + std::to_string(a.bottom) + "\n";
      }
    }
  }
  return t;
}

}  // namespace lblcheck::test_support
