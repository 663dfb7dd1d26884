// A concrete fuzz case built from a genome: the beacon layout and vehicle in
// the local frame, and the exact (noise-free) reply times. Pure function of
// the genome, so a corpus entry's genome rebuilds the identical case.
#pragma once

#include <cstdint>
#include <vector>

#include "core/ping.h"
#include "fuzz/genome.h"

namespace lblcheck::fuzz {

struct FuzzCase {
  LblConfig config;           // beacons, sound speed, turnaround
  Vec3 truth_end_m;           // where the vehicle is
  double scale_m = 100;       // size of the layout (tolerances scale with it)
  double water_depth_m = 20;  // deep enough for every beacon and the vehicle
  Vec3 box_lo_m = Vec3::Zero(), box_hi_m = Vec3::Zero();  // the beacons' bounding box
  double t0_s = 0.0;  // time of the case's ping (the first of a sequence)
};

// Ping time of a case: 0, or 10^gene s (long uptimes, where time counters wrap).
double ping_time_s(const Genome& g);

FuzzCase build_case(const Genome& g);

// Exact round-trip times from `truth` to every beacon of `config`.
std::vector<double> exact_twtt_s(const LblConfig& config, const Vec3& truth_end_m);

// A ping at known depth with the exact replies, at the case's time.
Ping exact_ping(const FuzzCase& c);

// Deterministic standard normal stream (splitmix64 + Box-Muller).
class NormalStream {
 public:
  explicit NormalStream(uint64_t seed) : state_(seed) {}
  double next();

 private:
  uint64_t state_;
};

}  // namespace lblcheck::fuzz
