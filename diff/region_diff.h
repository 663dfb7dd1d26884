// Two sweeps of one grid compared region by region: which failure regions
// are new, fixed, grown, shrunk or the same, by the area their leaves share.
// Regions are matched only with regions of the same attribution, so an
// estimator defect where there was a geometry limit counts as new.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "diff/report_folder.h"
#include "sweep/verdict.h"

namespace lblcheck::diff {

// kWorse: no new failing area, but a more severe verdict on some of it
// (NO_FIX become WRONG_FIX, a fix become a CRASH).
enum class RegionStatus { kNew, kGrown, kWorse, kShrunk, kSame, kFixed };
const char* to_string(RegionStatus status);

struct RegionChange {
  RegionStatus status = RegionStatus::kSame;
  sweep::Attribution attribution = sweep::Attribution::kNone;
  std::vector<std::string> before;  // region names in BEFORE's regions.json ("R1"); none if new
  std::string after;                // region name in AFTER's; empty when fixed
  double area_before_m2 = 0.0;      // of the matched BEFORE regions together
  double area_after_m2 = 0.0;
  double shared_m2 = 0.0;    // failing in both
  double iou = 0.0;          // shared / union
  double new_area_m2 = 0.0;  // failing after, not before (in this attribution)
  double worse_m2 = 0.0;     // failing in both, with a more severe verdict after
  std::array<double, 2> centroid_m{};
  std::array<double, 4> bbox_m{};
};

struct SweepDiff {
  std::vector<RegionChange> changes;  // AFTER's regions in report order, then the fixed ones
  int count(RegionStatus status) const;
  // A region new, grown or worse: failing area, or a verdict on it, the BEFORE
  // run did not have.
  bool anything_new() const;
};

// InputError when the two sweeps do not share one grid (area, base cells,
// refinement levels): leaves of different grids cannot be compared.
SweepDiff diff_sweeps(const SweepFolder& before, const SweepFolder& after);

}  // namespace lblcheck::diff
