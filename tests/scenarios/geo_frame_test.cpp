// The local frame about a surveyed origin against published and closed-form
// values, and surveyed beacons in scenario files.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "scenarios/geo_frame.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

constexpr double kA = 6378137.0, kF = 1 / 298.257223563;  // WGS-84
const double kE2 = kF * (2 - kF);

// Meridian and prime-vertical radii of curvature (closed forms).
double meridian_radius_m(double lat_deg) {
  const double s = std::sin(lat_deg * std::numbers::pi / 180);
  return kA * (1 - kE2) / std::pow(1 - kE2 * s * s, 1.5);
}
double parallel_radius_m(double lat_deg) {
  const double phi = lat_deg * std::numbers::pi / 180;
  return kA * std::cos(phi) / std::sqrt(1 - kE2 * std::sin(phi) * std::sin(phi));
}

TEST(GeoFrame, OneArcMinuteNorthIsAboutANauticalMile) {
  // The nautical mile (1852 m) is the mean arc-minute of latitude; at 45 deg
  // the published length of a degree of latitude is 111,132 m (1852.2 m/').
  const GeoFrame frame({45.0, 10.0});
  const Eigen::Vector2d p = frame.to_local_m({45.0 + 1.0 / 60, 10.0});
  EXPECT_NEAR(p.y(), 111132.0 / 60, 0.05);
  EXPECT_NEAR(p.y(), 1852.0, 1.0);
  EXPECT_NEAR(p.x(), 0.0, 1e-6);
  // And against the closed form of the meridian arc at the mid-latitude.
  EXPECT_NEAR(p.y(), meridian_radius_m(45.0 + 0.5 / 60) * std::numbers::pi / 180 / 60, 1e-3);
}

TEST(GeoFrame, EastScalesWithTheCosineOfLatitude) {
  // Published lengths of a degree of longitude: 111,320 m at the equator,
  // 55,800 m at 60 deg (WGS-84); in between the parallel's radius.
  for (const auto& [lat, metres_per_degree] :
       {std::pair{0.0, 111320.0}, std::pair{60.0, 55800.0}, std::pair{30.0, 96486.0}}) {
    const GeoFrame frame({lat, -3.0});
    const Eigen::Vector2d p = frame.to_local_m({lat, -3.0 + 1.0 / 60});
    EXPECT_NEAR(p.x(), metres_per_degree / 60, 0.05) << lat;
    EXPECT_NEAR(p.x(), parallel_radius_m(lat) * std::numbers::pi / 180 / 60, 1e-3) << lat;
    // On the tangent plane the parallel bends toward the pole:
    // y = x^2 tan(phi) / (2 N), N the prime-vertical radius.
    const double n_m = parallel_radius_m(lat) / std::cos(lat * std::numbers::pi / 180);
    EXPECT_NEAR(p.y(), p.x() * p.x() * std::tan(lat * std::numbers::pi / 180) / (2 * n_m), 1e-3)
        << lat;
  }
  const double ratio = GeoFrame({60.0, 0.0}).to_local_m({60.0, 1.0 / 60}).x() /
                       GeoFrame({0.0, 0.0}).to_local_m({0.0, 1.0 / 60}).x();
  EXPECT_NEAR(ratio, 0.5, 0.5 * 0.003);  // cos 60 deg, up to the ellipsoid's N(phi) / N(0)
}

TEST(GeoFrame, DistancesMatchTheGeodesic) {
  // Two beacons a few kilometres apart: the local frame's distance is the
  // geodesic's (Karney's algorithm) to well under a millimetre.
  const GeoFrame frame({-33.85, 151.2});
  const LatLon a{-33.86, 151.19}, b{-33.84, 151.215};
  double s12_m = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12_m);
  EXPECT_NEAR((frame.to_local_m(a) - frame.to_local_m(b)).norm(), s12_m, 1e-3);
  EXPECT_GT(s12_m, 2500.0);
}

TEST(GeoFrame, RoundTripsToTheSamePoint) {
  for (const LatLon origin : {LatLon{43.28, 5.35}, LatLon{-70.0, 179.9}, LatLon{0.0, 0.0}}) {
    const GeoFrame frame(origin);
    for (const Eigen::Vector2d& local :
         {Eigen::Vector2d(0, 0), Eigen::Vector2d(1234.5, -678.9), Eigen::Vector2d(-20000, 35000)}) {
      const LatLon p = frame.to_lat_lon(local);
      EXPECT_NEAR((frame.to_local_m(p) - local).norm(), 0.0, 1e-6);
      const Eigen::Vector2d back = frame.to_local_m(p);
      const LatLon again = frame.to_lat_lon(back);
      EXPECT_NEAR(again.lat_deg, p.lat_deg, 1e-10);
      EXPECT_NEAR(again.lon_deg, p.lon_deg, 1e-10);
    }
  }
}

TEST(GeoFrame, RefusesUnusablePositions) {
  EXPECT_FALSE(lat_lon_problem({std::nan(""), 0}).empty());
  EXPECT_FALSE(lat_lon_problem({90.5, 0}).empty());
  EXPECT_FALSE(lat_lon_problem({0, -180.5}).empty());
  EXPECT_TRUE(lat_lon_problem({90, 0}).empty());
  EXPECT_FALSE(lat_lon_problem({90, 0}, /*origin=*/true).empty());
}

const char* kGeoScenario = R"(name: geo
water: {depth_m: 40, sound_speed_mps: 1500}
origin: {lat_deg: 45, lon_deg: 10}
beacons:
  - {id: B1, lat_deg: 45, lon_deg: 10, z_m: 30}
  - {id: B2, lat_deg: 45.0166666666666667, lon_deg: 10, z_m: 30}
  - {id: B3, x_m: 500, y_m: 0, z_m: 30}
mission: {lat0_deg: 45.001, lon0_deg: 10.001, x1_m: 400, y1_m: 1500, depth_m: 10}
)";

TEST(SurveyedScenario, BeaconsAndMissionCornersArePlacedInTheLocalFrame) {
  const Scenario s = parse_scenario(kGeoScenario, "geo.yaml");
  ASSERT_EQ(s.beacons_lat_lon.size(), 3u);
  EXPECT_NEAR(s.beacons[1].pos_end_m.y(), 111132.0 / 60, 0.05);
  EXPECT_NEAR(s.beacons[1].pos_end_m.z(), 30.0, 0.0);  // depth is kept, not converted
  EXPECT_EQ(s.beacons[2].pos_end_m, Vec3(500, 0, 30));
  EXPECT_FALSE(s.beacons_lat_lon[2].has_value());
  ASSERT_TRUE(s.mission && s.mission->corner0_lat_lon);
  EXPECT_NEAR(s.mission->y0_m, 111132.0 / 1000, 0.01);
  EXPECT_NEAR(s.mission->x0_m, 78847.0 / 1000, 0.01);  // published: 78,847 m per degree at 45
  EXPECT_EQ(s.mission->x1_m, 400.0);
}

TEST(SurveyedScenario, WritesBothFramesAndReadsBackTheSame) {
  const Scenario s = parse_scenario(kGeoScenario, "geo.yaml");
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("lat_deg: 45.016666666666666"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# x_m 0.000, y_m 1852."), std::string::npos) << yaml;  // the other frame
  EXPECT_NE(yaml.find("# lat_deg 44.99999"), std::string::npos) << yaml;
  const Scenario back = parse_scenario(yaml, "back.yaml");
  for (size_t i = 0; i < s.beacons.size(); ++i) {
    EXPECT_EQ(back.beacons[i].pos_end_m, s.beacons[i].pos_end_m);
  }
  EXPECT_EQ(back.mission->x0_m, s.mission->x0_m);
  EXPECT_TRUE(back.mission->corner0_lat_lon.has_value());
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SurveyedScenario, RefusesWhatCannotBePlaced) {
  const std::string head = "water: {depth_m: 40, sound_speed_mps: 1500}\n";
  const std::string origin = "origin: {lat_deg: 45, lon_deg: 10}\n";
  EXPECT_NE(error_of(head + "beacons:\n  - {id: B1, lat_deg: 45, lon_deg: 10, z_m: 3}\n")
                .find("bad.yaml:3:14: field 'beacons[0].lat_deg'"),
            std::string::npos)
      << "lat/lon without an origin";
  EXPECT_NE(error_of(head + origin +
                     "beacons:\n  - {id: B1, lat_deg: 45, lon_deg: 10, x_m: 0, y_m: 0, z_m: 3}\n")
                .find("not both"),
            std::string::npos);
  const std::string nan_error =
      error_of(head + origin + "beacons:\n  - {id: B1, lat_deg: .nan, lon_deg: 10, z_m: 3}\n");
  EXPECT_NE(nan_error.find("bad.yaml:4:"), std::string::npos) << nan_error;
  EXPECT_NE(nan_error.find("beacons[0].lat_deg"), std::string::npos) << nan_error;
  const std::string range_error =
      error_of(head + origin + "beacons:\n  - {id: B1, lat_deg: 45, lon_deg: 190, z_m: 3}\n");
  EXPECT_NE(range_error.find("longitude must lie between -180 and 180"), std::string::npos)
      << range_error;
  EXPECT_NE(
      error_of(head + origin + "beacons:\n  - {id: B1, lat_deg: 45, z_m: 3}\n").find("lon_deg"),
      std::string::npos);
  EXPECT_NE(error_of(head + origin + "beacons:\n  - {id: B1, lat_deg: 46.5, lon_deg: 10, z_m: 3}\n")
                .find("from the origin"),
            std::string::npos);
  EXPECT_NE(error_of(head + "origin: {lat_deg: 90, lon_deg: 0}\nbeacons:\n  - {id: B1, x_m: 0, "
                            "y_m: 0, z_m: 3}\n")
                .find("pole"),
            std::string::npos);
}

}  // namespace
}  // namespace lblcheck
