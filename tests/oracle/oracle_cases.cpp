// Random oracle test cases (oracle_cases.h).
#include "tests/oracle/oracle_cases.h"

#include <cmath>
#include <sstream>

#include "core/straight_line_times.h"

namespace lblcheck::oracle_cases {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Replies from truth with timing noise; one reply (chosen by the caller) late.
Ping ping_from(const LblConfig& config, const Vec3& truth, bool with_depth, std::mt19937_64& rng,
               int late_index = -1, double late_one_way_s = 0.0) {
  std::normal_distribution<double> noise(0.0, kTimingSigmaS);
  Ping ping;
  ping.twtt_s = straight_line_one_way_s(config, truth);
  for (size_t i = 0; i < ping.twtt_s.size(); ++i) {
    double one_way_s = ping.twtt_s[i] + noise(rng);
    if (static_cast<int>(i) == late_index) one_way_s += late_one_way_s;
    ping.twtt_s[i] = round_trip_s(one_way_s, config.turnaround_s);
  }
  if (with_depth) ping.depth_m = truth.z();
  return ping;
}

LblConfig config_of(const std::vector<Vec3>& beacons, const Vec3& offset_m) {
  LblConfig config;
  config.sound_speed_mps = kSoundSpeedMps;
  config.turnaround_s = 0.01;
  for (size_t i = 0; i < beacons.size(); ++i) {
    std::string id = "B";  // by append: GCC 12 warns falsely on "B" + std::to_string(i)
    id += std::to_string(i);
    config.beacons.push_back({id, beacons[i] + offset_m});
  }
  return config;
}

// Beacons in a 1 km square at 0-100 m depth; half the cases 500 km from the origin.
std::vector<Vec3> random_layout(std::mt19937_64& rng, int n) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i)
    out.emplace_back(uniform(rng, -500, 500), uniform(rng, -500, 500), uniform(rng, 0, 100));
  return out;
}

// Beacons along a random horizontal line, off it by up to `thickness` of its length.
std::vector<Vec3> line_layout(std::mt19937_64& rng, int n, double thickness, Vec3* dir_out) {
  const double heading = uniform(rng, -M_PI, M_PI);
  const Vec3 dir(std::cos(heading), std::sin(heading), 0.0), side(-dir.y(), dir.x(), 0.0);
  const double length_m = uniform(rng, 200, 1500);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double along = length_m * (n == 1 ? 0.0 : double(i) / (n - 1) - 0.5);
    const double off = thickness * length_m * uniform(rng, -1, 1);
    out.push_back(dir * along + side * off + Vec3(0, 0, uniform(rng, 0, 100)));
  }
  if (dir_out) *dir_out = dir;
  return out;
}

Vec3 random_vehicle(std::mt19937_64& rng, double half_width_m) {
  return Vec3(uniform(rng, -half_width_m, half_width_m), uniform(rng, -half_width_m, half_width_m),
              uniform(rng, 0, 100));
}

Vec3 maybe_utm(std::mt19937_64& rng) {
  return uniform(rng, 0, 1) < 0.5 ? Vec3(uniform(rng, 3e5, 7e5), uniform(rng, 4e6, 6e6), 0.0)
                                  : Vec3::Zero();
}

}  // namespace

Case make_case(int kind, bool with_depth, std::mt19937_64& rng) {
  Case c;
  const Vec3 offset = maybe_utm(rng);
  const int n = std::uniform_int_distribution<int>(3, 8)(rng);
  std::vector<Vec3> beacons;
  Vec3 truth = random_vehicle(rng, 700);
  int late = -1;
  double late_s = 0.0;
  Vec3 dir = Vec3::UnitX();
  switch (kind) {
    case 0:
      c.what = "random layout";
      beacons = random_layout(rng, n);
      break;
    case 1:
      c.what = "random layout, one late reply";
      beacons = random_layout(rng, n);
      late = std::uniform_int_distribution<int>(0, n - 1)(rng);
      late_s = uniform(rng, 2e-3, 50e-3);
      break;
    case 2:
      c.what = "thin layout, one late reply";
      beacons = line_layout(rng, n, uniform(rng, 0.002, 0.04), &dir);
      late = std::uniform_int_distribution<int>(0, n - 1)(rng);
      late_s = uniform(rng, 2e-3, 50e-3);
      break;
    case 3:
      c.what = "thin layout";
      beacons = line_layout(rng, n, uniform(rng, 0.002, 0.04), &dir);
      break;
    case 4:
      c.what = "exactly collinear layout";
      beacons = line_layout(rng, n, 0.0, &dir);
      if (uniform(rng, 0, 1) < 0.5) {
        late = std::uniform_int_distribution<int>(0, n - 1)(rng);
        late_s = uniform(rng, 2e-3, 50e-3);
      }
      break;
    case 5: {
      c.what = "vehicle near a beacon";
      beacons = random_layout(rng, n);
      const Vec3& b = beacons[std::uniform_int_distribution<int>(0, n - 1)(rng)];
      truth = b + Vec3(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
      truth.z() = std::max(truth.z(), 0.5);
      if (uniform(rng, 0, 1) < 0.5) {
        late = std::uniform_int_distribution<int>(0, n - 1)(rng);
        late_s = uniform(rng, 2e-3, 50e-3);
      }
      break;
    }
    case 7:
      // Paper-sized arrays: a late reply moves the fit by much of the array.
      c.what = "100 m layout, one late reply";
      beacons = random_layout(rng, n);
      for (Vec3& b : beacons) b = Vec3(b.x() / 8, b.y() / 8, b.z() / 4);
      truth = random_vehicle(rng, 90);
      late = std::uniform_int_distribution<int>(0, n - 1)(rng);
      late_s = uniform(rng, 2e-3, 50e-3);
      break;
    default: {
      c.what = "vehicle on a baseline";
      beacons = uniform(rng, 0, 1) < 0.5 ? random_layout(rng, n)
                                         : line_layout(rng, n, uniform(rng, 0.0, 0.03), &dir);
      const Vec3& a = beacons[0];
      const Vec3& b = beacons[1];
      truth = a + (b - a) * uniform(rng, 0, 1);
      if (uniform(rng, 0, 1) < 0.5) {
        late = std::uniform_int_distribution<int>(0, n - 1)(rng);
        late_s = uniform(rng, 2e-3, 50e-3);
      }
      break;
    }
  }
  if (!with_depth && (kind == 4 || kind == 2 || kind == 3)) {
    // Without depth a line layout is a circle of solutions: give it height.
    for (Vec3& b : beacons) b.z() = uniform(rng, 0, 300);
  }
  c.config = config_of(beacons, offset);
  c.truth_m = truth + offset;
  c.ping = ping_from(c.config, c.truth_m, with_depth, rng, late, late_s);
  c.what += with_depth ? ", known depth" : ", no depth";
  if (late >= 0) c.what += ", reply " + std::to_string(late) + " late";
  return c;
}

// The case as C++ (to make a hand-picked test of it).
std::string as_code(const Case& c) {
  std::ostringstream out;
  out.precision(17);
  out << "\n  beacons {";
  for (const Beacon& b : c.config.beacons)
    out << "{" << b.pos_end_m.x() << ", " << b.pos_end_m.y() << ", " << b.pos_end_m.z() << "}, ";
  out << "}\n  twtt_s {";
  for (double t : c.ping.twtt_s) out << t << ", ";
  out << "}";
  if (c.ping.depth_m) out << "\n  depth_m " << *c.ping.depth_m;
  return out.str();
}

}  // namespace lblcheck::oracle_cases
