// The case builders: a concrete case built from a genome (the beacon layout
// and vehicle in the local frame, and the exact, noise-free reply times; a
// pure function of the genome, so a corpus entry's genome rebuilds the
// identical case), exact pings at any position, and the paper's square with
// its hand-picked hard places (near a beacon, on a baseline).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/clock_model.h"
#include "core/ping.h"
#include "lblcheck/conformance/genome.h"

namespace lblcheck::conformance {

struct Case {
  LblConfig config;           // beacons, sound speed, turnaround
  Vec3 truth_end_m;           // where the vehicle is
  double scale_m = 100;       // size of the layout (tolerances scale with it)
  double water_depth_m = 20;  // deep enough for every beacon and the vehicle
  Vec3 box_lo_m = Vec3::Zero(), box_hi_m = Vec3::Zero();  // the beacons' bounding box
  double t0_s = 0.0;  // time of the case's ping (the first of a sequence)
  // The vehicle's velocity while property 1's replies are timed (END, m/s;
  // zero: at rest). truth_end_m is then its place at the interrogation.
  Vec3 velocity_end_mps = Vec3::Zero();
  // One-way ranging (config.one_way): the clocks that time property 1's
  // replies, synchronised since_sync before t0_s. Perfect when two-way.
  ClockError vehicle_clock;
  std::vector<ClockError> beacon_clocks;  // one per beacon
  // The replies are not the exact ranges of one place: the vehicle moves, or
  // clocks that disagree time them.
  bool inexact() const;
};

// Ping time of a case: 0, or 10^gene s (long uptimes, where time counters wrap).
double ping_time_s(const Genome& g);

Case build_case(const Genome& g);

// Exact round-trip times from `truth` to every beacon of `config`.
std::vector<double> exact_twtt_s(const LblConfig& config, const Vec3& truth_end_m);

// A ping at known depth with the exact replies, at the case's time.
Ping exact_ping(const Case& c);
// The same, timed while the vehicle moves at c.velocity_end_mps (straight
// lines, core/vehicle_motion.h); the ping does not carry the motion, as the
// estimator is not told it.
Ping moving_exact_ping(const Case& c);
// Property 1's ping of a one-way case: each beacon transmits by its clock
// its delay after t0_s, the vehicle (moving at c.velocity_end_mps) times
// the arrival by its clock; the reply times are 2 x measured + delay.
Ping one_way_ping(const Case& c);
// Exact reply times for a vehicle at pos_end_m; the depth is included when asked.
Ping exact_ping(const LblConfig& config, const Vec3& pos_end_m, bool with_depth = true);

// Depth of the standard beacons (the paper's mid-water column).
inline constexpr double kStandardBeaconDepthM = 10.0;
// The paper's square: a 100 m square, a beacon at each corner at 10 m depth
// (B1 at the origin, counter-clockwise), 1535 m/s, no turnaround.
LblConfig standard_config();
// 0.5 m from beacon `index` (0-based) of standard_config() towards the centre
// in x and y (0.71 m horizontally), at the beacons' depth.
Vec3 near_standard_beacon(int index);
// Three points on the baseline between beacons a and b of standard_config(),
// at a quarter, half and three quarters of the way.
std::vector<Vec3> on_standard_baseline(int a, int b);

// prefix + n, appended (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string).
std::string numbered(std::string prefix, int n);

// Deterministic standard normal stream (splitmix64 + Box-Muller).
class NormalStream {
 public:
  explicit NormalStream(uint64_t seed) : state_(seed) {}
  double next();

 private:
  uint64_t state_;
};

}  // namespace lblcheck::conformance
