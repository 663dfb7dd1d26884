#include "diff/region_diff.h"

#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>

#include "core/errors.h"
#include "sweep/regions.h"

namespace lblcheck::diff {
namespace {

struct KeyHash {
  size_t operator()(const sweep::CellKey& k) const {
    return std::hash<int64_t>()(k.ix * 1000003 + k.iy) ^ (static_cast<size_t>(k.level) << 58);
  }
};
struct FailingLeaf {
  int region = -1;  // index in the side's regions
  sweep::Verdict verdict = sweep::Verdict::kPass;
};
using FailingLeaves = std::unordered_map<sweep::CellKey, FailingLeaf, KeyHash>;

FailingLeaves failing_leaves(const std::vector<sweep::CellResult>& cells,
                             const std::vector<sweep::Region>& regions) {
  FailingLeaves out;
  for (size_t r = 0; r < regions.size(); ++r)
    for (size_t c : regions[r].cells) out[cells[c].key] = {static_cast<int>(r), cells[c].verdict};
  return out;
}

// The failing leaf that is `key` or a coarser leaf containing it (levels
// from_level..to_level), or nullptr.
const FailingLeaf* leaf_containing(const FailingLeaves& leaves, const sweep::CellKey& key,
                                   int from_level, int to_level) {
  for (int level = from_level; level <= to_level; ++level) {
    const auto it = leaves.find(sweep::SweepGrid::ancestor(key, level));
    if (it != leaves.end()) return &it->second;
  }
  return nullptr;
}

void require_same_grid(const SweepFolder& a, const SweepFolder& b) {
  const sweep::SweepGrid &g = a.grid, &h = b.grid;
  const bool same = g.x0_m == h.x0_m && g.y0_m == h.y0_m && g.x1_m == h.x1_m && g.y1_m == h.y1_m &&
                    g.nx == h.nx && g.ny == h.ny && g.max_level == h.max_level;
  if (!same)
    throw InputError((b.dir / "summary.json").string(), "area_m",
                     "the two sweeps have different grids (area, spacing or refinement levels): "
                     "run both with the same --area-m, --spacing-m and --refine-levels");
  // The same scenario name may hold other beacons: the content's fingerprint
  // decides where both folders state it (folders from before it: the name).
  const std::string fa = provenance_field(a.provenance, "scenario_fingerprint");
  const std::string fb = provenance_field(b.provenance, "scenario_fingerprint");
  if (!fa.empty() && !fb.empty() && fa != fb)
    throw InputError((b.dir / "summary.json").string(), "provenance.scenario_fingerprint",
                     "the two sweeps ran on different scenarios (" + fa + " before, " + fb +
                         " after), though both may be named '" + a.scenario +
                         "': run both on the same scenario file");
  // Other reply times, noise or tolerance would make a region look fixed (or
  // new) that the estimator never changed.
  for (const auto& [key, value] : a.experiment.items()) {
    if (b.experiment.contains(key) && b.experiment[key] == value) continue;
    throw InputError((b.dir / "summary.json").string(), key,
                     "differs between the two sweeps (" + value.dump() + " before, " +
                         (b.experiment.contains(key) ? b.experiment[key].dump() : "none") +
                         " after): run both with the same options, only the estimator changed");
  }
}

}  // namespace

const char* to_string(RegionStatus status) {
  switch (status) {
    case RegionStatus::kNew:
      return "new";
    case RegionStatus::kGrown:
      return "grown";
    case RegionStatus::kWorse:
      return "worse";
    case RegionStatus::kShrunk:
      return "shrunk";
    case RegionStatus::kSame:
      return "same";
    case RegionStatus::kFixed:
      return "fixed";
  }
  return "?";
}

int SweepDiff::count(RegionStatus status) const {
  int n = 0;
  for (const RegionChange& c : changes) n += c.status == status ? 1 : 0;
  return n;
}

bool SweepDiff::anything_new() const {
  return count(RegionStatus::kNew) + count(RegionStatus::kGrown) + count(RegionStatus::kWorse) > 0;
}

SweepDiff diff_sweeps(const SweepFolder& before, const SweepFolder& after) {
  require_same_grid(before, after);
  const sweep::SweepGrid& grid = after.grid;
  const std::vector<sweep::Region> rb = sweep::find_regions(before.grid, before.cells);
  const std::vector<sweep::Region> ra = sweep::find_regions(after.grid, after.cells);
  const FailingLeaves lb = failing_leaves(before.cells, rb), la = failing_leaves(after.cells, ra);

  // Leaves of one 3 x 3 refinement lattice either nest or do not meet: the
  // area two regions share is each leaf of one inside a leaf (or the same
  // leaf) of the other, counted once from the finer side. Where they share
  // it, a more severe verdict after (NO_FIX become WRONG_FIX: a confident
  // wrong answer where there was none) is a regression too.
  struct Overlap {
    double shared_m2 = 0.0, worse_m2 = 0.0;
  };
  std::map<std::pair<int, int>, Overlap> overlaps;  // (before, after) region
  const auto add = [&](const FailingLeaf& b, const FailingLeaf& a, int level) {
    if (rb[b.region].attribution != ra[a.region].attribution) return;
    Overlap& o = overlaps[{b.region, a.region}];
    o.shared_m2 += grid.area_m2(level);
    if (sweep::verdict_severity(a.verdict) > sweep::verdict_severity(b.verdict))
      o.worse_m2 += grid.area_m2(level);
  };
  for (const auto& [key, b] : lb)
    if (const FailingLeaf* a = leaf_containing(la, key, 0, key.level)) add(b, *a, key.level);
  for (const auto& [key, a] : la)
    if (const FailingLeaf* b = leaf_containing(lb, key, 0, key.level - 1)) add(*b, a, key.level);

  SweepDiff out;
  std::vector<bool> before_matched(rb.size(), false);
  for (size_t a = 0; a < ra.size(); ++a) {
    RegionChange c;
    c.attribution = ra[a].attribution;
    c.after = ra[a].name();
    c.area_after_m2 = ra[a].area_m2;
    c.centroid_m = ra[a].centroid_m;
    c.bbox_m = ra[a].bbox_m;
    for (const auto& [pair, o] : overlaps) {
      if (pair.second != static_cast<int>(a)) continue;
      c.before.push_back(rb[pair.first].name());
      c.area_before_m2 += rb[pair.first].area_m2;
      c.shared_m2 += o.shared_m2;
      c.worse_m2 += o.worse_m2;
      before_matched[pair.first] = true;
    }
    c.new_area_m2 = std::max(0.0, c.area_after_m2 - c.shared_m2);
    const double union_m2 = c.area_after_m2 + c.area_before_m2 - c.shared_m2;
    c.iou = union_m2 > 0.0 ? c.shared_m2 / union_m2 : 0.0;
    // Areas are sums of the same leaf areas: equal up to rounding only.
    const double eps_m2 = 1e-9 * std::max(c.area_after_m2, c.area_before_m2);
    if (c.before.empty()) {
      c.status = RegionStatus::kNew;
    } else if (c.new_area_m2 > eps_m2) {
      c.status = RegionStatus::kGrown;
    } else if (c.worse_m2 > eps_m2) {
      c.status = RegionStatus::kWorse;
    } else if (c.area_before_m2 - c.shared_m2 > eps_m2) {
      c.status = RegionStatus::kShrunk;
    } else {
      c.status = RegionStatus::kSame;
    }
    out.changes.push_back(std::move(c));
  }
  for (size_t b = 0; b < rb.size(); ++b) {
    if (before_matched[b]) continue;
    RegionChange c;
    c.status = RegionStatus::kFixed;
    c.attribution = rb[b].attribution;
    c.before = {rb[b].name()};
    c.area_before_m2 = rb[b].area_m2;
    c.centroid_m = rb[b].centroid_m;
    c.bbox_m = rb[b].bbox_m;
    out.changes.push_back(std::move(c));
  }
  return out;
}

}  // namespace lblcheck::diff
