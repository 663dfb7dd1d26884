#include "reports/internal/ref_label_layout.h"

#include <algorithm>
#include <cmath>

namespace lblcheck::reports {

std::vector<double> ref_label_drops_px(const std::vector<RefLabel>& labels, double height_px,
                                       double gap_px) {
  std::vector<double> drops(labels.size(), 0.0);
  // Placed left to right, each below every earlier label it is near.
  std::vector<std::size_t> order(labels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return labels[a].x_px < labels[b].x_px; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    double drop = 0.0;
    bool moved = true;
    // Several neighbours may stack: move down until clear of all of them.
    while (moved) {
      moved = false;
      for (std::size_t m = 0; m < k; ++m) {
        const std::size_t j = order[m];
        if (std::abs(labels[i].x_px - labels[j].x_px) >= height_px) continue;
        const double top = drops[j], bottom = drops[j] + labels[j].length_px + gap_px;
        if (drop + labels[i].length_px + gap_px > top && drop < bottom) {
          drop = bottom;
          moved = true;
        }
      }
    }
    drops[i] = drop;
  }
  return drops;
}

}  // namespace lblcheck::reports
