// What `lblcheck demo` runs: the paper reproduced end to end with the
// estimator under test, every section written under one output folder and
// linked from its index.html.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "transport/estimator_under_test.h"

namespace lblcheck::demo {

struct DemoOptions {
  std::string scenario = "paper";
  EstimatorUnderTest estimator{"builtin:paper-like", {}};
  double sweep_spacing_m = 2.0;
  double table_spacing_m = 5.0;  // must divide the receiver area
  int threads = 0;               // 0: one per core
  std::filesystem::path output_dir;
};

struct DemoResult {
  bool estimator_defect = false;  // the sweep found an ESTIMATOR_DEFECT region
  std::filesystem::path index_html;
  double elapsed_s = 0.0;
};

// One line per step, for the user watching a long run.
using DemoProgress = std::function<void(const std::string& line)>;

// Throws InputError for a scenario without a mission or a bad option (the
// sweep spacing is the option field sweep_spacing_m). Sections that the
// scenario cannot support (no image method in a profile) are left out and
// listed on the page.
DemoResult run_demo(const DemoOptions& options, const DemoProgress& progress);

}  // namespace lblcheck::demo
