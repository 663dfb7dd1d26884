// The paper's Figure 6 as files: compare_models (GRT against the image
// method) for every receiver of a scenario's grid and every beacon, written
// as DIR/model_std.csv (receiver,beacon,x_m,y_m,range_m,std,std_rel),
// DIR/model_std.png (std per receiver number, one series per beacon) and
// DIR/model_std_map.png (worst std_rel over the beacons, over the square).
// Shared by `lblcheck compare-models` and `lblcheck demo`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "replies/model_comparison.h"
#include "scenarios/scenario.h"

namespace lblcheck {

struct ModelStdReportOptions {
  std::string fan;                     // uniform | equal-solid-angle; empty: the scenario's grt.fan
  std::string weights = "normalized";  // normalized | quadrature
  int threads = 0;                     // <= 0: every hardware thread; results do not depend on it
};

struct ModelStdReport {
  std::vector<ModelStdRow> rows;  // receiver-major, as compare_models returns them
  std::string what;               // "<fan> fan, <weights>", as in the figures' titles
  std::size_t worst = 0;          // index in rows of the largest std_rel
  const ModelStdRow& worst_row() const { return rows[worst]; }
};

// Compares the models and writes the three files into `dir` (created if
// missing; each file written atomically). Throws InputError naming --fan or
// --weights for bad options, or compare_models' InputError (a depth-dependent
// profile, a receiver on a beacon) before anything is written.
ModelStdReport write_model_std_report(const Scenario& scenario,
                                      const ModelStdReportOptions& options,
                                      const std::filesystem::path& dir);

}  // namespace lblcheck
