// What a sweep keeps of one sampled vehicle position: enough to write every
// output (cells.csv, heatmaps, regions) and to resume a sweep bit-exactly.
// The full ping is not kept: it is a pure function of the position and the
// seed (see cell_ping.h), so a reproducer recomputes it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sweep/grid.h"
#include "sweep/verdict.h"

namespace lblcheck::sweep {

struct CellResult {
  CellKey key;              // the leaf this sample is the centre of (updated when refined)
  double x_m = 0, y_m = 0;  // the vehicle position sampled (fixed once computed)
  Verdict verdict = Verdict::kPass;
  Attribution attribution = Attribution::kNone;
  double est_x_m = 0, est_y_m = 0;  // NaN without a fix
  double err_m = 0;                 // horizontal estimator error; NaN without a fix
  double oracle_err_m = 0;          // horizontal oracle error; NaN without an oracle fix
  double hdop = 0;

  bool failing() const { return verdict != Verdict::kPass; }
};

// One line of the cells.partial stream (no newline), every double written in
// its shortest round-trip form so a resumed sweep reproduces files bit-exactly.
std::string format_cell_record(const CellResult& cell);
// The same line appended to `out`: a sweep writes one per cell, so no
// field goes through a string of its own.
void append_cell_record(std::string& out, const CellResult& cell);
// Parses a line written by format_cell_record; nullopt for a torn or foreign line.
std::optional<CellResult> parse_cell_record(std::string_view line);

// Shortest round-trip decimal text for a double ("nan" for NaN).
std::string format_double(double value);
void append_double(std::string& out, double value);

}  // namespace lblcheck::sweep
