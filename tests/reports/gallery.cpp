// Scratch: renders the fixtures into a folder for looking at.
#include <chrono>
#include <cstdio>

#include "figure_fixtures.h"

using namespace lblcheck::reports;
int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : "/tmp/gallery";
  std::filesystem::create_directories(dir);
  auto t0 = std::chrono::steady_clock::now();
  render_line_plot(test::signal_plot(), dir / "signal.png");
  render_line_plot(test::trajectory_plot(), dir / "trajectory.png");
  render_heatmap(test::verdict_map(101), dir / "verdict.png");
  render_heatmap(test::error_map(101), dir / "error.png");
  auto t1 = std::chrono::steady_clock::now();
  render_heatmap(test::verdict_map(1001), dir / "verdict1001.png");
  auto t2 = std::chrono::steady_clock::now();
  std::printf("4 figures %.3f s, 1001^2 verdict %.3f s\n",
              std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
}
