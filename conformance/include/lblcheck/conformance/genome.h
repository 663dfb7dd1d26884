// A fuzz case's genes: every random choice of a case is one double in a fixed
// table of genes, each with a range and a NOMINAL value (the paper's geometry:
// a 100 m square of 4 beacons at 10 m, the vehicle at 10 m, 1535 m/s, no
// turnaround, no offset). Why our own genome rather than rc::gen::inRange:
// RapidCheck's integer ranges shrink to their lower edge and rc::check owns
// the seed and the clock; a fuzz *tool* needs a fixed seed to give the same
// cases, a wall-clock budget, and shrinking TOWARDS THE NOMINAL geometry. A
// genome does all three in ~100 lines, and the same genome is what a corpus
// entry stores, so a failure replays bit-for-bit from its file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lblcheck::conformance {

enum Gene : int {
  kLayoutKind,    // 0 square, 1 random, 2 near-collinear, 3 large-baseline square
  kBeaconCount,   // 3..8
  kBaselineM,     // side of the layout (m)
  kBeaconDepthM,  // depth of every beacon (m)
  kLayoutJitter,  // 0..1: random displacement of square/collinear beacons (fraction of side)
  kLayoutSeed,    // random layouts and per-beacon jitter
  kVehicleKind,   // 0 inside, 1 outside, 2 near a beacon, 3 on a baseline, 4 the centre
  kVehicleU,      // 0..1 position parameters of the vehicle kind
  kVehicleV,
  kVehicleDepthM,  // m
  kSoundSpeedMps,  // m/s
  kTurnaroundS,    // s
  kOffsetEastM,    // translation of the whole scene (UTM-size offsets), property 3
  kOffsetNorthM,
  kRotationRad,      // rotation of the whole scene about the vertical, property 3
  kNoiseSigmaS,      // one-way timing noise (s), property 5
  kDropouts,         // replies removed, property 4
  kOutlierBeacon,    // which reply is late, property 8 (mod beacon count)
  kOutlierDelayS,    // extra round-trip delay of the late reply (s)
  kBadKind,          // which bad input, property 6
  kBadBeacon,        // which beacon carries it (mod beacon count)
  kPermutationSeed,  // beacon order, property 2
  kNoiseSeed,
  // Appended genes (a genome text written before they existed reads back
  // with them at their nominal values).
  kBeaconDepthSpreadM,    // 0..40: beacon depths spread about kBeaconDepthM (3-D layouts)
  kPriorKind,             // 0 none, 1 exact, 2 metres off, 3 far off, 4 on a beacon, 5 mirror root
  kPriorU,                // 0..1: direction / size of the prior's offset
  kPingTimeLog10S,        // 0: pings at t = 0; else at t = 10^gene s (up to ~30 years of uptime)
  kHeadingRad,            // direction of travel of a ping sequence
  kStreakKind,            // 0 every reply lost, 1 two replies only, 2 one reply late
  kStreakStart,           // first ping of the streak in a sequence (after some owed fixes)
  kStreakLength,          // pings in the streak
  kVehicleSpeedMps,       // 0..3: the vehicle moves (along kHeadingRad) while property 1 times it
  kTurnaroundSpreadS,     // 0..0.02: each transponder's own delay, kTurnaroundS + up to this
  kOneWay,                // 1: one-way ranging (synchronised clocks), property 1 times it so
  kVehicleClockOffsetS,   // the vehicle clock's error when synchronised (s)
  kVehicleClockDriftPpm,  // and its drift (ppm)
  kBeaconClockOffsetS,    // 0..5e-4: each beacon clock's error, up to this either way
  kBeaconClockDriftPpm,   // 0..0.5: each beacon clock's drift, up to this either way
  kSinceSyncS,            // time from the clocks' synchronisation to the ping (s)
  kGeneCount
};

struct GeneSpec {
  const char* name;
  double lo, hi;     // inclusive range
  double nominal;    // shrink target
  bool integer;      // rounded to an integer
  double p_nominal;  // probability that generation picks the nominal value outright
};

const GeneSpec& gene_spec(int gene);

using Genome = std::vector<double>;  // kGeneCount values

// The nominal genome (the paper's geometry).
Genome nominal_genome();
// A genome drawn from a 64-bit seed (splitmix64): same seed, same genome.
Genome random_genome(uint64_t seed);
// Seed of case i of a run (so that case i is reproducible on its own).
uint64_t case_seed(uint64_t run_seed, uint64_t case_index);
// Shrink candidates of `g`, most aggressive first: each gene set to its
// nominal value, then moved halfway towards it. A greedy shrinker takes the
// first candidate that still fails and starts again.
std::vector<Genome> shrink_candidates(const Genome& g);
// "v0,v1,..." with round-trip precision, and back (false on malformed text).
// A shorter genome (from a corpus written before genes were appended) reads
// back with the missing genes at their nominal values.
std::string genome_to_text(const Genome& g);
bool genome_from_text(const std::string& text, Genome* out);

}  // namespace lblcheck::conformance
