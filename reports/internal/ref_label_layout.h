// Where the labels of vertical reference lines go (internal to the reports
// library, pure so it is tested without drawing). Each label reads upwards
// beside its line from just below the top edge; lines closer together than a
// label's height (arrivals a fraction of a millisecond apart in a signal
// plot) would print their labels over each other, so such a label is moved
// down, below the ones it would touch.
#pragma once

#include <vector>

namespace lblcheck::reports {

struct RefLabel {
  double x_px = 0.0;       // the line's position
  double length_px = 0.0;  // the label's length along the line
};

// How far below the top each label starts, in pixels, in input order. Labels
// whose lines are at least `height_px` apart all start at 0.
std::vector<double> ref_label_drops_px(const std::vector<RefLabel>& labels, double height_px,
                                       double gap_px);

}  // namespace lblcheck::reports
