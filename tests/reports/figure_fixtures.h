// Figures shaped like the ones the issues need (a Figure 4-like signal, a
// trajectory, a verdict map, an error map), shared by the rendering tests.
#pragma once

#include <filesystem>
#include <string>

#include "reports/plot.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck::reports::test {

// A fresh empty folder under the system temp dir (tests/support/scratch_dir.h).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = test_support::fresh_scratch_dir("reports_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

LinePlot signal_plot();      // decaying 12 kHz bursts, arrivals and trigger levels
LinePlot trajectory_plot();  // lawnmower path, fixes, missing fixes, beacons; equal aspect
Heatmap verdict_map(int n);  // n x n categorical map with a central hole, beacons, outline
Heatmap error_map(int n);    // n x n log-scale error map with NaN cells and beacons

}  // namespace lblcheck::reports::test
