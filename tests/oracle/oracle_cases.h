// Random oracle test cases (3-8 beacons, one late reply, thin and exactly
// collinear layouts, vehicles near a beacon or on a baseline, UTM-sized
// offsets, with and without depth), drawn by kind from a seeded generator:
// shared by the global-minimum test and the fast-path sameness test.
#pragma once

#include <random>
#include <string>

#include "core/ping.h"

namespace lblcheck::oracle_cases {

constexpr double kSoundSpeedMps = 1500.0;
constexpr double kTimingSigmaS = 1e-5;
constexpr int kKinds = 8;

struct Case {
  std::string what;
  LblConfig config;
  Ping ping;
  Vec3 truth_m = Vec3::Zero();
};

// One case of kind 0..kKinds-1 (random layout, random with a late reply,
// thin with a late reply, thin, exactly collinear, vehicle near a beacon,
// vehicle on a baseline, 100 m layout with a late reply), drawn from rng.
Case make_case(int kind, bool with_depth, std::mt19937_64& rng);

// The case as C++ (to make a hand-picked test of it).
std::string as_code(const Case& c);

}  // namespace lblcheck::oracle_cases
