// Gene table, seeded generation and nominal-directed shrinking.
#include "lblcheck/conformance/genome.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "conformance/src/random_stream.h"

namespace lblcheck::conformance {
namespace {

// name, lo, hi, nominal, integer, p_nominal. Structural genes keep the paper's
// value half the time so that defects planted at paper coordinates are hit.
constexpr GeneSpec kGenes[kGeneCount] = {
    {"layout_kind", 0, 3, 0, true, 0.5},
    {"beacon_count", 3, 8, 4, true, 0.5},
    {"baseline_m", 20, 5000, 100, false, 0.6},
    {"beacon_depth_m", 1, 50, 10, false, 0.6},
    {"layout_jitter", 0, 1, 0, false, 0.5},
    {"layout_seed", 0, 1e6, 0, true, 0.0},
    {"vehicle_kind", 0, 4, 0, true, 0.0},
    {"vehicle_u", 0, 1, 0.5, false, 0.0},
    {"vehicle_v", 0, 1, 0.5, false, 0.0},
    {"vehicle_depth_m", 0.5, 100, 10, false, 0.6},
    {"sound_speed_mps", 1400, 1600, 1535, false, 0.6},
    {"turnaround_s", 0, 0.05, 0, false, 0.6},
    {"offset_east_m", -8e5, 8e5, 0, false, 0.3},
    {"offset_north_m", -1e7, 1e7, 0, false, 0.3},
    {"rotation_rad", -std::numbers::pi, std::numbers::pi, 0, false, 0.3},
    {"noise_sigma_s", 1e-6, 1e-4, 1e-5, false, 0.3},
    {"dropouts", 0, 8, 0, true, 0.3},
    {"outlier_beacon", 0, 7, 0, true, 0.0},
    {"outlier_delay_s", 0.002, 0.05, 0.005, false, 0.3},
    {"bad_kind", 0, 9, 0, true, 0.0},
    {"bad_beacon", 0, 7, 0, true, 0.0},
    {"permutation_seed", 0, 1e6, 0, true, 0.0},
    {"noise_seed", 0, 1e6, 0, true, 0.0},
    {"beacon_depth_spread_m", 0, 40, 0, false, 0.6},
    {"prior_kind", 0, 5, 0, true, 0.3},
    {"prior_u", 0, 1, 0.5, false, 0.0},
    {"ping_time_log10_s", 0, 9.5, 0, false, 0.5},
    {"heading_rad", -std::numbers::pi, std::numbers::pi, 0, false, 0.3},
    {"streak_kind", 0, 2, 0, true, 0.0},
    {"streak_start", 5, 12, 5, true, 0.3},
    {"streak_length", 1, 10, 3, true, 0.3},
    {"vehicle_speed_mps", 0, 3, 0, false, 0.7},
    {"turnaround_spread_s", 0, 0.02, 0, false, 0.6},
    {"one_way", 0, 1, 0, true, 0.7},
    {"vehicle_clock_offset_s", -2e-3, 2e-3, 0, false, 0.5},
    {"vehicle_clock_drift_ppm", -0.5, 0.5, 0, false, 0.5},
    {"beacon_clock_offset_s", 0, 5e-4, 0, false, 0.5},
    {"beacon_clock_drift_ppm", 0, 0.5, 0, false, 0.5},
    {"since_sync_s", 0, 86400, 3600, false, 0.5},
};

}  // namespace

const GeneSpec& gene_spec(int gene) {
  return kGenes[gene];
}

Genome nominal_genome() {
  Genome g(kGeneCount);
  for (int i = 0; i < kGeneCount; ++i) g[i] = kGenes[i].nominal;
  return g;
}

Genome random_genome(uint64_t seed) {
  uint64_t state = seed;
  Genome g(kGeneCount);
  for (int i = 0; i < kGeneCount; ++i) {
    const GeneSpec& s = kGenes[i];
    const double pick = unit(state), where = unit(state);
    double v = pick < s.p_nominal ? s.nominal : s.lo + where * (s.hi - s.lo);
    if (s.integer) v = std::floor(s.lo + where * (s.hi - s.lo + 1.0 - 1e-9));
    if (s.integer && pick < s.p_nominal) v = s.nominal;
    g[i] = v;
  }
  return g;
}

std::vector<Genome> shrink_candidates(const Genome& g) {
  std::vector<Genome> out;
  // First the whole nominal case: a defect at the paper's own geometry (the
  // centre of the square) shrinks there in one step, whatever it started as.
  if (g != nominal_genome()) out.push_back(nominal_genome());
  for (int i = 0; i < kGeneCount; ++i) {
    if (g[i] == kGenes[i].nominal) continue;
    Genome c = g;
    c[i] = kGenes[i].nominal;
    out.push_back(std::move(c));
  }
  for (int i = 0; i < kGeneCount; ++i) {
    const GeneSpec& s = kGenes[i];
    double half = 0.5 * (g[i] + s.nominal);
    if (s.integer) half = std::trunc(half);  // towards nominal for integers below/above
    if (half == g[i] || half == s.nominal) continue;
    // Stop halving once the step is negligible against the range.
    if (std::fabs(half - g[i]) < 1e-6 * (s.hi - s.lo)) continue;
    Genome c = g;
    c[i] = half;
    out.push_back(std::move(c));
  }
  return out;
}

std::string genome_to_text(const Genome& g) {
  std::string out;
  char buf[64];
  for (size_t i = 0; i < g.size(); ++i) {
    const auto r = std::to_chars(buf, buf + sizeof(buf), g[i]);
    if (i) out += ',';
    out.append(buf, r.ptr);
  }
  return out;
}

bool genome_from_text(const std::string& text, Genome* out) {
  Genome g;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    double v = 0.0;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) return false;
    g.push_back(v);
    p = r.ptr;
    if (p < end && *p != ',') return false;
    if (p < end) ++p;
  }
  // Genes are only ever appended: an older, shorter genome keeps its meaning.
  if (g.empty() || g.size() > static_cast<size_t>(kGeneCount)) return false;
  for (size_t i = g.size(); i < static_cast<size_t>(kGeneCount); ++i)
    g.push_back(kGenes[i].nominal);
  for (int i = 0; i < kGeneCount; ++i)
    if (g[i] < kGenes[i].lo || g[i] > kGenes[i].hi) return false;
  *out = std::move(g);
  return true;
}

uint64_t case_seed(uint64_t run_seed, uint64_t case_index) {
  uint64_t z = run_seed * 0x9e3779b97f4a7c15ull + case_index * 0xd1b54a32d192ed03ull + 1;
  z = (z ^ (z >> 31)) * 0xbf58476d1ce4e5b9ull;
  return z ^ (z >> 29);
}

}  // namespace lblcheck::conformance
