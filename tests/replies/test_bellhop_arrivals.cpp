// Bellhop's ASCII arrivals files in: the reader (both header forms, errors
// naming the line and field for malformed files), and the arr: reply source
// against the image method on flat-bottom isovelocity water, where Bellhop's
// eigen-rays are the image rays, so the two must time the same reply.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>

#include "core/errors.h"
#include "replies/arrivals_grid.h"
#include "replies/bellhop_arrivals.h"
#include "replies/reply_source_factory.h"
#include "scenarios/bellhop_env.h"
#include "scenarios/scenario.h"
#include "tests/replies/image_arr_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/text_file.h"

namespace lblcheck {
namespace {

namespace fs = std::filesystem;
using test_support::image_arr_text;
using test_support::ImageWater;

fs::path scratch(const std::string& name) {
  const fs::path dir = test_support::fresh_scratch_dir("bellhop_arr_" + name);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// The paper's square at 1500 m/s; `bottom` the bottom's reflection.
Scenario square(double bottom = 1.0, double b2_depth_m = 10.0) {
  const std::string yaml = std::string(R"(name: arr-test
water: {depth_m: 20, sound_speed_mps: 1500}
surface_reflection: -1
bottom_reflection: )") + (bottom < 0 ? "-1" : "1") +
                           R"(
beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 10}
  - {id: B2, x_m: 100, y_m: 0, z_m: )" +
                           std::to_string(b2_depth_m) + R"(}
  - {id: B3, x_m: 100, y_m: 100, z_m: 10}
  - {id: B4, x_m: 0, y_m: 100, z_m: 10}
turnaround_s: 0
signal: {frequency_hz: 12000, duration_s: 0.01, ramp_cycles: 3, sample_rate_hz: 192000,
         source_level: 1, receiver_sensitivity: 1}
receiver_grid: {x0_m: 0, y0_m: 0, x1_m: 100, y1_m: 100, nx: 10, ny: 8, depth_m: 10,
                cell_centred: true}
trigger_levels: [0.005]
max_bounces: 10
)";
  return parse_scenario(yaml, "arr-test.yaml");
}

ImageWater water_of(const Scenario& s) {
  ImageWater w;
  w.depth_m = s.water.depth_m;
  w.c_mps = s.water.sound_speed.speed_mps[0];
  w.surface_reflection = s.water.surface_reflection;
  w.bottom_reflection = s.water.bottom_reflection;
  w.max_bounces = s.max_bounces;
  w.frequency_hz = s.signal.frequency_hz;
  return w;
}

// Sparse on purpose: between receivers the interpolation is exact for
// straight rays, however far apart they are.
const std::vector<double> kRanges{0.01, 5, 10, 20, 40, 80, 150};

// ---- the reader ----------------------------------------------------------

TEST(BellhopArrivalsReader, ReadsTheHandWrittenFile) {
  const BellhopArrivals f = read_bellhop_arrivals("tests/replies/data/isovelocity_2d.arr");
  EXPECT_FALSE(f.headerless);
  EXPECT_EQ(f.frequency_hz, 12000.0);
  EXPECT_EQ(f.source_depths_m, std::vector<double>{10.0});
  EXPECT_EQ(f.receiver_depths_m, std::vector<double>{10.0});
  EXPECT_EQ(f.receiver_ranges_m, (std::vector<double>{30.0, 60.0}));
  ASSERT_EQ(f.receivers.size(), 2u);
  ASSERT_EQ(f.at(0, 0, 0).size(), 5u);
  const BellhopArrival& surface = f.at(0, 0, 0)[1];
  EXPECT_DOUBLE_EQ(surface.amplitude, 2.773500981e-02);
  EXPECT_EQ(surface.phase_deg, 180.0);
  EXPECT_DOUBLE_EQ(surface.delay_s, 2.4037008503e-02);
  EXPECT_EQ(surface.top_bounces, 1);
  EXPECT_EQ(surface.bottom_bounces, 0);
  EXPECT_EQ(surface.line, 9u);
  EXPECT_EQ(f.at(0, 0, 1)[4].line, 18u);
}

TEST(BellhopArrivalsReader, TheOlderHeaderlessFormReadsTheSame) {
  const BellhopArrivals a = read_bellhop_arrivals("tests/replies/data/isovelocity_2d.arr");
  const BellhopArrivals b = read_bellhop_arrivals("tests/replies/data/isovelocity_headerless.arr");
  EXPECT_TRUE(b.headerless);
  EXPECT_EQ(a.frequency_hz, b.frequency_hz);
  EXPECT_EQ(a.source_depths_m, b.source_depths_m);
  EXPECT_EQ(a.receiver_depths_m, b.receiver_depths_m);
  EXPECT_EQ(a.receiver_ranges_m, b.receiver_ranges_m);
  ASSERT_EQ(a.receivers.size(), b.receivers.size());
  for (std::size_t i = 0; i < a.receivers.size(); ++i) {
    ASSERT_EQ(a.receivers[i].size(), b.receivers[i].size());
    for (std::size_t k = 0; k < a.receivers[i].size(); ++k) {
      EXPECT_EQ(a.receivers[i][k].delay_s, b.receivers[i][k].delay_s);
      EXPECT_EQ(a.receivers[i][k].amplitude, b.receivers[i][k].amplitude);
      EXPECT_EQ(a.receivers[i][k].phase_deg, b.receivers[i][k].phase_deg);
    }
  }
}

TEST(BellhopArrivalsReader, AcceptsFortranSpellings) {
  // A D exponent, a leading '+', the flag without quotes, a wrapped line,
  // an imaginary delay below the smallest double (0, not infinite).
  const BellhopArrivals f = parse_bellhop_arrivals(
      "2D\n 1.2D+04\n 1 10.0\n 1 +10\n 1 30\n 1\n 1\n 3.3333333D-02 0 2.0D-02 -1e-400 0.0\n "
      "0.0 0 0\n",
      "wrapped.arr");
  EXPECT_EQ(f.frequency_hz, 12000.0);
  ASSERT_EQ(f.at(0, 0, 0).size(), 1u);
  EXPECT_DOUBLE_EQ(f.at(0, 0, 0)[0].delay_s, 0.02);
}

struct Malformed {
  std::string name;
  std::string text;
  std::string where;  // "file:LINE"
  std::string field;
  std::string says;
};

// The hand-written file's text with line `line` (1-based) replaced.
std::string with_line(const std::string& text, std::size_t line, const std::string& replacement) {
  std::istringstream in(text);
  std::string out, l;
  for (std::size_t n = 1; std::getline(in, l); ++n) out += (n == line ? replacement : l) + "\n";
  return out;
}

TEST(BellhopArrivalsReader, MalformedFilesNameTheLineAndField) {
  const std::string good = test_support::read_text("tests/replies/data/isovelocity_2d.arr");
  const std::string arrival9 =
      "  2.773500981E-02  180.000000  2.4037008503E-02  0.0  -33.690068  33.690068  1  0";
  std::string truncated = good.substr(0, good.rfind("  1.386750491E-02"));
  truncated += "  1.386750491E-02  180.000000\n";
  const std::vector<Malformed> cases{
      {"3D", "'3D'\n" + good.substr(5), "m.arr:1", "flag", "3-D (BELLHOP3D)"},
      {"not arr", "hello world\n", "m.arr:1", "flag", "not a Bellhop ASCII arrivals file"},
      {"truncated", truncated, "m.arr:18", "delay_s", "the file ends"},
      {"empty", "", "m.arr:1", "flag", "the file ends"},
      {"NaN delay", with_line(good, 9, "  2.77E-02  180.0  NaN  0.0  -33.6  33.6  1  0"), "m.arr:9",
       "delay_s", "NaN and infinite"},
      {"inf amplitude", with_line(good, 9, "  Infinity  180.0  2.4E-02  0.0  -33.6  33.6  1  0"),
       "m.arr:9", "amplitude", "NaN and infinite"},
      {"NaN range", with_line(good, 5, "  2  30.0  nan"), "m.arr:5", "Rr[2]", "NaN"},
      {"count above the maximum", with_line(good, 7, "  6"), "m.arr:7", "Narr", "outside 0 .. 5"},
      {"count too small", with_line(good, 7, "  4"), "m.arr:12", "Narr", "a count above is wrong"},
      {"zero ranges", with_line(good, 5, "  0"), "m.arr:5", "Nrr", "outside 1 .. 100000"},
      {"huge count", with_line(good, 4, "  999999999  10.0"), "m.arr:4", "Nrz", "outside"},
      {"negative delay", with_line(good, 9, "  2.77E-02  180.0  -2.4E-02  0.0  -33.6  33.6  1  0"),
       "m.arr:9", "delay_s", "negative"},
      {"amplifying delay",
       with_line(good, 9, "  2.77E-02  180.0  2.4E-02  1e-6  -33.6  33.6  1  0"), "m.arr:9",
       "delay_imag_s", "would amplify"},
      {"fractional bounces", with_line(good, 9, arrival9.substr(0, arrival9.size() - 4) + "1.5  0"),
       "m.arr:9", "top_bounces", "whole number"},
      {"repeated range", with_line(good, 5, "  2  30.0  30.0"), "m.arr:5", "Rr", "given twice"},
      {"negative range", with_line(good, 5, "  2  -30.0  60.0"), "m.arr:5", "Rr[1]", "negative"},
      {"trailing data", good + " 1 2 3\n", "m.arr:19", "", "data after the last receiver"},
  };
  for (const Malformed& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      (void)parse_bellhop_arrivals(c.text, "m.arr");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), c.where) << e.what();
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_NE(e.message().find(c.says), std::string::npos) << e.what();
    }
  }
}

TEST(BellhopArrivalsReader, TooManyReceiversAreRefusedBeforeTheyAreRead) {
  std::string text = "'2D'\n12000\n1 10\n1000";
  for (int i = 0; i < 1000; ++i) text += " " + std::to_string(i);
  text += "\n1001";
  for (int i = 0; i < 1001; ++i) text += " " + std::to_string(i);
  text += "\n";
  try {
    (void)parse_bellhop_arrivals(text, "big.arr");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "Nsz/Nrz/Nrr") << e.what();
    EXPECT_NE(e.message().find("1 x 1000 x 1001 receivers"), std::string::npos) << e.what();
  }
}

TEST(ArrivalsGrid, APhaseThatIsNoSignIsTheCarriersPhase) {
  const std::string good = test_support::read_text("tests/replies/data/isovelocity_2d.arr");
  for (const auto& [degrees, sign, phase_rad] :
       {std::tuple{90.0, 1.0, std::numbers::pi / 2}, std::tuple{-90.0, 1.0, -std::numbers::pi / 2},
        std::tuple{450.0, 1.0, std::numbers::pi / 2}, std::tuple{540.0, -1.0, 0.0},
        std::tuple{1800.0001, 1.0, 0.0}, std::tuple{-180.0, -1.0, 0.0}}) {
    SCOPED_TRACE(degrees);
    const std::string line =
        "  1.58E-02  " + std::to_string(degrees) + "  4.2E-02  0.0  -18.4  18.4  1  0";
    const ArrivalsGrid grid(parse_bellhop_arrivals(with_line(good, 15, line), "m.arr"), 0);
    const auto at60 = grid.at(60.0, 10.0);
    ASSERT_TRUE(at60.has_value());
    const auto ray = std::find_if(at60->begin(), at60->end(),
                                  [](const Arrival& a) { return a.time_s == 4.2e-2; });
    ASSERT_NE(ray, at60->end());
    EXPECT_EQ(ray->amplitude, sign * 1.58e-2);
    EXPECT_NEAR(ray->phase_rad, phase_rad, 1e-12);
    // Between receivers the family keeps the nearest receiver's phase.
    const auto at50 = grid.at(50.0, 10.0);
    ASSERT_TRUE(at50.has_value());
    const auto phased = std::count_if(at50->begin(), at50->end(),
                                      [](const Arrival& a) { return a.phase_rad != 0.0; });
    EXPECT_EQ(phased, phase_rad == 0.0 ? 0 : 1);
    for (const Arrival& a : *at50) {
      if (a.phase_rad != 0.0) {
        EXPECT_NEAR(a.phase_rad, phase_rad, 1e-12);
      }
    }
  }
}

// ---- the receiver grid ---------------------------------------------------

TEST(ArrivalsGrid, SignsAttenuationAndTheGridsEdges) {
  const BellhopArrivals f = parse_bellhop_arrivals(
      "'2D'\n 12000\n 1 10\n 1 10\n 2 30 60\n 2\n"
      " 2\n 0.03 180 0.02 -1e-5 0 0 1 0\n 0.02 360 0.03 0 0 0 1 1\n"
      " 1\n 0.015 0 0.04 0 0 0 0 0\n",
      "edges.arr");
  const ArrivalsGrid grid(f, 0);
  const auto at30 = grid.at(30.0, 10.0);
  ASSERT_TRUE(at30.has_value());
  ASSERT_EQ(at30->size(), 2u);
  EXPECT_DOUBLE_EQ((*at30)[0].amplitude,
                   -0.03 * std::exp(-2.0 * std::numbers::pi * 12000.0 * 1e-5));
  EXPECT_EQ((*at30)[1].amplitude, 0.02);  // 360 degrees: +
  EXPECT_EQ((*at30)[0].surface_bounces, 1);
  // Off the ranges or the one depth (beyond 1 mm): nothing known there.
  EXPECT_FALSE(grid.at(29.99, 10.0).has_value());
  EXPECT_FALSE(grid.at(60.01, 10.0).has_value());
  EXPECT_FALSE(grid.at(45.0, 10.01).has_value());
  EXPECT_TRUE(grid.at(45.0, 10.0009).has_value());
  EXPECT_FALSE(grid.at(std::nan(""), 10.0).has_value());
  // Between them a family missing at one receiver is the nearest's, or left out.
  const auto near30 = grid.at(35.0, 10.0);
  ASSERT_TRUE(near30.has_value());
  ASSERT_EQ(near30->size(), 2u);  // the 60 m direct ray is not at 30 m, and 30 m is nearer
  EXPECT_EQ((*near30)[0].time_s, 0.02);
  const auto near60 = grid.at(55.0, 10.0);
  ASSERT_TRUE(near60.has_value());
  ASSERT_EQ(near60->size(), 1u);
  EXPECT_EQ((*near60)[0].time_s, 0.04);
}

// ---- the arr: source against the image method ----------------------------

struct Agreement {
  int compared = 0, direct = 0, later = 0, none = 0;
  double worst_s = 0.0;
};

// Over the square from (start, start) in steps; `start` > 0 keeps off the
// vertical below a beacon, which a file's ranges start beyond.
Agreement compare(const ReplySource& arr, const ReplySource& image, double z_m, double step_m,
                  double start_m = 0.0) {
  Agreement a;
  for (double x = start_m; x <= 100.0; x += step_m) {
    for (double y = start_m; y <= 100.0; y += step_m) {
      const Vec3 p(x, y, z_m);
      const auto got = arr.replies(p);
      const auto want = image.replies(p);
      for (std::size_t b = 0; b < got.size(); ++b) {
        SCOPED_TRACE("beacon " + std::to_string(b) + " at " + std::to_string(x) + "," +
                     std::to_string(y));
        ++a.compared;
        EXPECT_EQ(got[b].label(), want[b].label());
        if (!want[b].replied) {
          ++a.none;
          continue;
        }
        (want[b].is_direct() ? a.direct : a.later)++;
        a.worst_s = std::max(a.worst_s, std::abs(got[b].one_way_s - want[b].one_way_s));
      }
    }
  }
  return a;
}

TEST(ArrivalsReplySource, OneFileForEveryBeaconTimesTheImageMethodsReplies) {
  const fs::path dir = scratch("one_file");
  for (const double bottom : {1.0, -1.0}) {
    const Scenario s = square(bottom);
    const fs::path file = dir / (bottom > 0 ? "rigid.arr" : "soft.arr");
    write(file, image_arr_text(water_of(s), {10.0}, {10.0}, kRanges));
    for (const double level : {0.005, 0.013, 0.03}) {
      SCOPED_TRACE("bottom " + std::to_string(bottom) + ", level " + std::to_string(level));
      const auto arr = make_reply_source("arr:" + file.string(), s, level);
      const auto image = make_reply_source("image", s, level);
      const Agreement a = compare(*arr, *image, 10.0, 3.7);
      EXPECT_LT(a.worst_s, 1e-9);
      EXPECT_GT(a.direct + a.later, 0);
      if (level == 0.013) {
        EXPECT_GT(a.later, 0);  // beyond the direct path's bound
      }
      std::printf(
          "bottom %+g level %g: %d replies compared (%d direct, %d later, %d none), "
          "worst %.3g s\n",
          bottom, level, a.compared, a.direct, a.later, a.none, a.worst_s);
    }
  }
}

TEST(ArrivalsReplySource, TheOlderFormTimesTheSame) {
  const fs::path dir = scratch("older");
  const Scenario s = square();
  write(dir / "new.arr", image_arr_text(water_of(s), {10.0}, {10.0}, kRanges));
  write(dir / "old.arr", image_arr_text(water_of(s), {10.0}, {10.0}, kRanges, true));
  const auto a = make_reply_source("arr:" + (dir / "new.arr").string(), s, 0.013);
  const auto b = make_reply_source("arr:" + (dir / "old.arr").string(), s, 0.013);
  for (const Vec3& p : {Vec3(3, 4, 10), Vec3(50, 61, 10), Vec3(97, 13, 10)}) {
    const auto ra = a->replies(p), rb = b->replies(p);
    for (std::size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i].one_way_s, rb[i].one_way_s);
  }
}

TEST(ArrivalsReplySource, BetweenReceiverDepthsTheCurvatureIsTakenOff) {
  // Delay^2 is quadratic in depth ((z - a)^2 / c^2), so linear interpolation
  // over depth adds (z - z0)(z1 - z) / c^2 to it; the source takes that off
  // with the water's sound speed, and times the image method's replies.
  const fs::path dir = scratch("depths");
  const Scenario s = square();
  const ImageWater w = water_of(s);
  write(dir / "depths.arr", image_arr_text(w, {10.0}, {8.0, 10.0, 12.0}, kRanges));
  for (const double level : {0.005, 0.013}) {
    const auto arr = make_reply_source("arr:" + (dir / "depths.arr").string(), s, level);
    const auto image = make_reply_source("image", s, level);
    for (const double z : {8.0, 9.0, 10.0, 11.0, 11.5, 12.0}) {
      SCOPED_TRACE("z " + std::to_string(z) + ", level " + std::to_string(level));
      EXPECT_LT(compare(*arr, *image, z, 9.1, 0.5).worst_s, 1e-9);
    }
  }
  // Linear alone (no sound speed): the direct ray's delay^2 is off by
  // exactly (z - z0)(z1 - z) / c^2, 72 us at 4.5 m from the source.
  const ArrivalsGrid grid(read_bellhop_arrivals(dir / "depths.arr"), 0);
  for (const double r : {4.5, 30.0, 120.0}) {
    const auto linear = grid.at(r, 9.0);
    ASSERT_TRUE(linear.has_value());
    const double truth_s = std::hypot(r, 1.0) / w.c_mps;
    EXPECT_EQ((*linear)[0].bounces(), 0);
    EXPECT_NEAR((*linear)[0].time_s, std::sqrt(truth_s * truth_s + 1.0 / (w.c_mps * w.c_mps)),
                1e-15);
    EXPECT_NEAR(grid.at(r, 9.0, w.c_mps)->front().time_s, truth_s, 1e-15);
  }
}

TEST(ArrivalsReplySource, OutsideTheReceiversThereIsNoReply) {
  const fs::path dir = scratch("outside");
  const Scenario s = square();
  write(dir / "short.arr", image_arr_text(water_of(s), {10.0}, {10.0}, {5.0, 10.0, 60.0}));
  const auto arr = make_reply_source("arr:" + (dir / "short.arr").string(), s, 0.005);
  const auto near = arr->replies(Vec3(3, 0, 10));    // 3 m from B1: below the first range
  const auto far = arr->replies(Vec3(30, 30, 10));   // within 60 m of B1 only
  const auto deep = arr->replies(Vec3(30, 30, 11));  // off the receivers' depth
  EXPECT_FALSE(near[0].replied);
  EXPECT_EQ(near[0].label(), "none");
  EXPECT_TRUE(far[0].replied);
  EXPECT_FALSE(far[1].replied);
  EXPECT_FALSE(deep[0].replied);
  EXPECT_TRUE(arr->replies(Vec3(0, 0, 10))[0].replied);  // at the beacon: immediate, as image
}

TEST(ArrivalsReplySource, FilesAreMatchedToBeaconsByIdOrByTheExportsNames) {
  const fs::path dir = scratch("per_beacon");
  const Scenario s = square(1.0, 15.0);  // B2 deeper: its own file
  const ImageWater w = water_of(s);
  write(dir / "at10.arr", image_arr_text(w, {10.0}, {10.0}, kRanges));
  write(dir / "at15.arr", image_arr_text(w, {15.0}, {10.0}, kRanges));
  write(dir / "both.arr", image_arr_text(w, {10.0, 15.0}, {10.0}, kRanges));
  const auto image = make_reply_source("image", s, 0.005);
  const std::string a10 = (dir / "at10.arr").string(), a15 = (dir / "at15.arr").string();
  const auto listed =
      make_reply_source("arr:B1=" + a10 + ",B2=" + a15 + ",B3=" + a10 + ",B4=" + a10, s, 0.005);
  EXPECT_LT(compare(*listed, *image, 10.0, 7.3).worst_s, 1e-9);
  // One file whose source depths hold every beacon's depth serves them all.
  const auto both = make_reply_source("arr:" + (dir / "both.arr").string(), s, 0.005);
  EXPECT_LT(compare(*both, *image, 10.0, 7.3).worst_s, 1e-9);
  // A folder: DIR/lblcheck_<ID>.arr, the names export-bellhop's runs give.
  const fs::path folder = dir / "bellhop";
  fs::create_directories(folder);
  for (const char* id : {"B1", "B3", "B4"})
    fs::copy_file(a10, folder / ("lblcheck_" + std::string(id) + ".arr"));
  fs::copy_file(a15, folder / "lblcheck_B2.arr");
  const auto from_dir = make_reply_source("arr:" + folder.string(), s, 0.005);
  EXPECT_LT(compare(*from_dir, *image, 10.0, 7.3).worst_s, 1e-9);

  const auto refused = [&](const std::string& spec, const std::string& says) {
    SCOPED_TRACE(spec);
    try {
      (void)make_reply_source(spec, s, 0.005);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("arr:" + a10, "no source depth at beacon B2's depth 15 m");
  refused("arr:B1=" + a10 + ",B2=" + a15, "no arrivals file for beacon(s) B3, B4");
  refused("arr:B1=" + a10 + ",B9=" + a10, "no beacon 'B9'");
  refused("arr:B1=" + a10 + ",B1=" + a10, "given twice");
  refused("arr:B1", "does not exist");
  refused("arr:", "arr: needs a file");
  refused("arr:" + (dir / "missing.arr").string(), "does not exist");
  fs::remove(folder / "lblcheck_B3.arr");
  refused("arr:" + folder.string(), "beacon B3's arrivals file");
  refused("arr:B1=" + a10 + ",B2", "is not BEACON=FILE.arr");
  ImageWater other = w;
  other.frequency_hz = 10000.0;
  write(dir / "10k.arr", image_arr_text(other, {10.0, 15.0}, {10.0}, kRanges));
  refused("arr:" + (dir / "10k.arr").string(), "computed at 10000 Hz");
}

// export-bellhop's receivers, arrivals written for exactly its ranges: on
// every grid receiver the arr: reply is the image method's.
TEST(ArrivalsReplySource, RoundTripWithTheExportsReceivers) {
  const fs::path dir = scratch("round_trip");
  const Scenario s = square();
  for (const Beacon& b : s.beacons) {
    const BellhopEnvironment env = bellhop_environment(s, b.id);
    std::vector<double> ranges_m;
    for (const double r_km : env.ranges_km) ranges_m.push_back(1000.0 * r_km);
    write(dir / ("lblcheck_" + b.id + ".arr"),
          image_arr_text(water_of(s), {b.pos_end_m.z()}, {s.grid.depth_m}, ranges_m));
  }
  for (const double level : {0.005, 0.013}) {
    const auto arr = make_reply_source("arr:" + dir.string(), s, level);
    const auto image = make_reply_source("image", s, level);
    double worst_s = 0.0;
    for (int i = 0; i < s.grid.size(); ++i) {
      const Vec3 p = s.grid.point(i);
      const auto got = arr->replies(p), want = image->replies(p);
      for (std::size_t b = 0; b < got.size(); ++b) {
        ASSERT_EQ(got[b].label(), want[b].label()) << "receiver " << i << " beacon " << b;
        if (want[b].replied)
          worst_s = std::max(worst_s, std::abs(got[b].one_way_s - want[b].one_way_s));
      }
    }
    EXPECT_LT(worst_s, 1e-9);
  }
}

}  // namespace
}  // namespace lblcheck
