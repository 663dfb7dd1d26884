#include "acoustics/internal/grt_coalesce.h"

#include <algorithm>
#include <cmath>

namespace lblcheck {

Arrivals coalesce_arrivals(Arrivals in, double tolerance_s) {
  std::sort(in.begin(), in.end(), [](const Arrival& a, const Arrival& b) {
    if (a.surface_bounces != b.surface_bounces) return a.surface_bounces < b.surface_bounces;
    if (a.bottom_bounces != b.bottom_bounces) return a.bottom_bounces < b.bottom_bounces;
    return a.time_s < b.time_s;
  });
  Arrivals out;
  for (size_t i = 0; i < in.size();) {
    const Arrival& first = in[i];
    double amp = 0.0, weight = 0.0, t_moment = 0.0, s_moment = 0.0;
    size_t j = i;
    for (;
         j < in.size() && in[j].surface_bounces == first.surface_bounces &&
         in[j].bottom_bounces == first.bottom_bounces && in[j].time_s - first.time_s <= tolerance_s;
         ++j) {
      const double w = std::abs(in[j].amplitude);
      amp += in[j].amplitude;
      weight += w;
      t_moment += w * (in[j].time_s - first.time_s);
      s_moment += w * (in[j].path_m - first.path_m);
    }
    Arrival merged = first;
    merged.amplitude = amp;
    if (weight > 0.0) {
      merged.time_s = first.time_s + t_moment / weight;
      merged.path_m = first.path_m + s_moment / weight;
    }
    out.push_back(merged);
    i = j;
  }
  std::stable_sort(out.begin(), out.end(), [](const Arrival& a, const Arrival& b) {
    if (a.time_s != b.time_s) return a.time_s < b.time_s;
    return a.bounces() < b.bounces();
  });
  return out;
}

}  // namespace lblcheck
