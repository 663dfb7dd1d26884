// Unit tests of the sweep's parts: grid, records, verdicts and attribution,
// seeded noise, reply sources, regions across refinement levels.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "replies/reply_source_factory.h"
#include "scenarios/scenario.h"
#include "sweep/cell_ping.h"
#include "sweep/cell_result.h"
#include "sweep/grid.h"
#include "sweep/regions.h"
#include "sweep/verdict.h"

namespace lblcheck::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SweepGrid, DividesTheAreaEvenlyCloseToTheSpacing) {
  const SweepGrid g = SweepGrid::make(0, 0, 100, 100, 3.0, 2);
  EXPECT_EQ(g.nx, 33);
  EXPECT_DOUBLE_EQ(g.dx_m, 100.0 / 33);
  EXPECT_DOUBLE_EQ(g.x_centre({0, 0, 0}), 0.5 * 100.0 / 33);
  EXPECT_EQ(g.nx_at(2), 33 * 9);
  // The middle child of a cell has the parent's centre.
  const CellKey parent{0, 7, 11};
  const CellKey child = SweepGrid::middle_child(parent);
  EXPECT_NEAR(g.x_centre(child), g.x_centre(parent), 1e-12);
  EXPECT_NEAR(g.y_centre(child), g.y_centre(parent), 1e-12);
  EXPECT_EQ(SweepGrid::ancestor(child, 0), parent);
}

TEST(SweepGrid, RejectsBadAreasAndSpacings) {
  EXPECT_THROW(SweepGrid::make(10, 0, 0, 100, 2, 0), InputError);
  EXPECT_THROW(SweepGrid::make(0, 0, 100, 100, 0, 0), InputError);
  EXPECT_THROW(SweepGrid::make(0, 0, 100, 100, kNaN, 0), InputError);
  EXPECT_THROW(SweepGrid::make(0, 0, 1e6, 1e6, 0.01, 0), InputError);  // 1e16 cells
  EXPECT_THROW(SweepGrid::make(0, 0, 100, 100, 2, 9), InputError);
}

TEST(CellRecord, RoundTripsBitExactlyIncludingNaN) {
  CellResult c;
  c.key = {2, 123, 456};
  c.x_m = 0.1 + 0.2;
  c.y_m = 1.0 / 3.0;
  c.verdict = Verdict::kNoFix;
  c.attribution = Attribution::kEstimatorDefect;
  c.est_x_m = kNaN;
  c.est_y_m = kNaN;
  c.err_m = kNaN;
  c.oracle_err_m = 1.2345678901234567e-11;
  c.hdop = 1.0000000000000002;
  const auto back = parse_cell_record(format_cell_record(c));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->key, c.key);
  EXPECT_EQ(back->x_m, c.x_m);
  EXPECT_EQ(back->y_m, c.y_m);
  EXPECT_EQ(back->verdict, c.verdict);
  EXPECT_EQ(back->attribution, c.attribution);
  EXPECT_TRUE(std::isnan(back->err_m));
  EXPECT_EQ(back->oracle_err_m, c.oracle_err_m);
  EXPECT_EQ(back->hdop, c.hdop);
}

TEST(CellRecord, RejectsTornAndForeignLines) {
  CellResult c;
  const std::string line = format_cell_record(c);
  EXPECT_FALSE(parse_cell_record(line.substr(0, line.size() / 2)));
  EXPECT_FALSE(parse_cell_record("hello world"));
  EXPECT_FALSE(parse_cell_record(line + " extra"));
}

OracleFix good_oracle(const Vec3& at) {
  OracleFix o;
  o.usable = true;
  o.termination = OracleTermination::kConverged;
  o.geometry = GeometryClass::kWellPosed;
  o.pos_end_m = at;
  o.hdop = 1.0;
  o.crb_horizontal_m = 0.02;
  return o;
}

FixOutcome fix_at(const Vec3& at) {
  FixOutcome f;
  f.kind = FixKind::kOk;
  f.pos_end_m = at;
  return f;
}

TEST(Judge, VerdictsFollowTheOutcomeAndTheTolerance) {
  const Vec3 truth(50, 50, 10);
  const std::vector<double> twtt(4, 0.1);
  const ToleranceOptions tol;  // 1 cm floor, no noise
  EXPECT_EQ(
      judge(truth, fix_at(truth + Vec3(0.005, 0, 0)), good_oracle(truth), twtt, {}, tol).verdict,
      Verdict::kPass);
  const Judgement wrong =
      judge(truth, fix_at(truth + Vec3(0.02, 0, 0)), good_oracle(truth), twtt, {}, tol);
  EXPECT_EQ(wrong.verdict, Verdict::kWrongFix);
  EXPECT_EQ(wrong.attribution, Attribution::kEstimatorDefect);
  EXPECT_NEAR(wrong.est_err_m, 0.02, 1e-12);
  FixOutcome f;
  for (auto [kind, verdict] : {std::pair{FixKind::kNoFix, Verdict::kNoFix},
                               {FixKind::kCrash, Verdict::kCrash},
                               {FixKind::kTimeout, Verdict::kTimeout},
                               {FixKind::kInvalidInput, Verdict::kInvalid},
                               {FixKind::kError, Verdict::kInvalid}}) {
    f.kind = kind;
    EXPECT_EQ(judge(truth, f, good_oracle(truth), twtt, {}, tol).verdict, verdict);
  }
  // "OK" with a NaN position breaks the contract.
  EXPECT_EQ(judge(truth, fix_at(Vec3(kNaN, kNaN, 10)), good_oracle(truth), twtt, {}, tol).verdict,
            Verdict::kInvalid);
}

TEST(Judge, WithADepthReadingZIsJudgedToo) {
  const Vec3 truth(50, 50, 10);
  const std::vector<double> twtt(4, 0.1);
  OracleFix o = good_oracle(truth);
  o.solved_dims = 2;  // the ping carried the depth
  const Judgement surface = judge(truth, fix_at(Vec3(50, 50, 0)), o, twtt, {}, {});
  EXPECT_EQ(surface.verdict, Verdict::kWrongFix);
  EXPECT_EQ(surface.attribution, Attribution::kEstimatorDefect);
  EXPECT_NEAR(surface.est_dz_m, 10.0, 1e-12);
  o.solved_dims = 3;  // no depth reading: z is the estimator's to find, judged horizontally
  EXPECT_EQ(judge(truth, fix_at(Vec3(50, 50, 9.5)), o, twtt, {}, {}).verdict, Verdict::kPass);
}

TEST(Judge, TheWrongOfTwoRootsUnflaggedIsAnEstimatorDefect) {
  const Vec3 truth(50, 20, 10);
  const Vec3 mirror(50, -20, 10);  // across the line of two beacons
  const std::vector<double> twtt(2, 0.1);
  OracleFix o = good_oracle(truth);
  o.geometry = GeometryClass::kAmbiguous;
  o.mirror_pos_end_m = mirror;
  const Judgement wrong = judge(truth, fix_at(mirror), o, twtt, {}, {});
  EXPECT_EQ(wrong.verdict, Verdict::kUnflaggedAmbiguity);
  EXPECT_EQ(wrong.attribution, Attribution::kEstimatorDefect);
  // Flagged, the same fix is the geometry's limit, as before.
  FixOutcome flagged = fix_at(mirror);
  flagged.flags = kFlagAmbiguous;
  const Judgement told = judge(truth, flagged, o, twtt, {}, {});
  EXPECT_EQ(told.verdict, Verdict::kWrongFix);
  EXPECT_EQ(told.attribution, Attribution::kGeometryLimit);
  // With a prior at the mirror, the mirror is the right root: the truth,
  // unflagged, is then the wrong one.
  EXPECT_EQ(judge(truth, fix_at(truth), o, twtt, {}, {}, mirror).verdict,
            Verdict::kUnflaggedAmbiguity);
  EXPECT_EQ(judge(truth, fix_at(mirror), o, twtt, {}, {}, mirror).verdict, Verdict::kWrongFix);
}

TEST(Judge, NoiseWidensTheToleranceByKTimesTheOracleBound) {
  const Vec3 truth(50, 50, 10);
  const std::vector<double> twtt(4, 0.1);
  ToleranceOptions tol;
  tol.noise_sigma_s = 1e-5;
  tol.k_sigma = 5.0;
  const Judgement j =
      judge(truth, fix_at(truth + Vec3(0.09, 0, 0)), good_oracle(truth), twtt, {}, tol);
  EXPECT_NEAR(j.tolerance_m, 0.01 + 5 * 0.02, 1e-12);
  EXPECT_EQ(j.verdict, Verdict::kPass);
  tol.noise_sigma_s = 0.0;  // the same error without noise is a wrong fix
  EXPECT_EQ(
      judge(truth, fix_at(truth + Vec3(0.09, 0, 0)), good_oracle(truth), twtt, {}, tol).verdict,
      Verdict::kWrongFix);
}

TEST(Judge, AttributionSeparatesSignalGeometryAndEstimator) {
  const Vec3 truth(50, 50, 10);
  const ToleranceOptions tol;
  FixOutcome nofix;
  nofix.kind = FixKind::kNoFix;
  // A reply missing (nothing triggered): the signal's fault.
  EXPECT_EQ(judge(truth, nofix, good_oracle(truth), {0.1, 0.1, kNaN, 0.1}, {}, tol).attribution,
            Attribution::kSignal);
  // A later arrival triggered beacon 2.
  EXPECT_EQ(
      judge(truth, nofix, good_oracle(truth), {0.1, 0.1, 0.1, 0.1}, {true, false, true, true}, tol)
          .attribution,
      Attribution::kSignal);
  // Direct replies, but the geometry is ambiguous.
  OracleFix ambiguous = good_oracle(truth);
  ambiguous.geometry = GeometryClass::kAmbiguous;
  ambiguous.mirror_pos_end_m = Vec3(50, -50, 10);  // mirrored across a baseline
  EXPECT_EQ(judge(truth, nofix, ambiguous, {0.1, 0.1, 0.1, 0.1}, {}, tol).attribution,
            Attribution::kGeometryLimit);
  // Ambiguous only in depth (3-D solve, coplanar beacons): horizontally unique.
  OracleFix depth_mirror = good_oracle(truth);
  depth_mirror.geometry = GeometryClass::kAmbiguous;
  depth_mirror.mirror_pos_end_m = truth + Vec3(0, 0, 0.5);
  EXPECT_EQ(judge(truth, nofix, depth_mirror, {0.1, 0.1, 0.1, 0.1}, {}, tol).attribution,
            Attribution::kEstimatorDefect);
  OracleFix ill = good_oracle(truth);
  ill.geometry = GeometryClass::kIllConditioned;
  EXPECT_EQ(judge(truth, nofix, ill, {0.1, 0.1, 0.1, 0.1}, {}, tol).attribution,
            Attribution::kGeometryLimit);
  // Biased times (oracle well-posed but off by 10 cm): agreeing with the
  // oracle is the signal's fault, refusing to fix is the estimator's.
  const Vec3 off = truth + Vec3(0.1, 0, 0);
  EXPECT_EQ(judge(truth, fix_at(off), good_oracle(off), {0.1, 0.1, 0.1, 0.1}, {}, tol).attribution,
            Attribution::kSignal);
  EXPECT_EQ(judge(truth, nofix, good_oracle(off), {0.1, 0.1, 0.1, 0.1}, {}, tol).attribution,
            Attribution::kEstimatorDefect);
}

TEST(SeededNormal, IsDeterministicAndStandard) {
  EXPECT_EQ(seeded_normal(7, 42), seeded_normal(7, 42));
  EXPECT_NE(seeded_normal(7, 42), seeded_normal(8, 42));
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = seeded_normal(3, static_cast<uint64_t>(i));
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.04);
}

TEST(ReplySource, ExactIsDistanceOverTheNominalSpeed) {
  const Scenario paper = load_scenario("paper");
  const auto source = make_reply_source("exact", paper, 0.005);
  const auto r = source->replies(Vec3(30, 40, 10));
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].is_direct());
  EXPECT_EQ(r[0].label(), "direct");
  EXPECT_NEAR(r[0].one_way_s, 50.0 / 1535.0, 1e-15);
}

TEST(ReplySource, ImageTimesComeFromTriggerDetection) {
  const Scenario paper = load_scenario("paper");
  const auto low = make_reply_source("image", paper, 0.005);
  const auto r = low->replies(Vec3(30, 40, 10));
  for (const auto& b : r) EXPECT_TRUE(b.is_direct()) << b.label();
  // Within the ramp of the direct arrival: at most 3 carrier cycles late.
  EXPECT_GT(r[0].one_way_s, 50.0 / 1535.0);
  EXPECT_LT(r[0].one_way_s, 50.0 / 1535.0 + 3.0 / 12000.0);
  // At 0.013 V the direct path cannot trigger beyond 1/0.013 = 76.9 m.
  const auto high = make_reply_source("image", paper, 0.013);
  const auto far = high->replies(Vec3(95, 95, 10));  // 134 m from beacon 1
  EXPECT_FALSE(far[0].is_direct());
  EXPECT_NE(far[0].label(), "direct");
}

TEST(ReplySource, UnknownAndPendingSourcesAreClearInputErrors) {
  const Scenario paper = load_scenario("paper");
  EXPECT_THROW(make_reply_source("sonar", paper, 0.005), InputError);
  EXPECT_THROW(make_reply_source("image", paper, 0.0), InputError);
  // Until acoustics/ provides GRT here, asking for it is a clear error, not a crash.
  try {
    EXPECT_NE(make_reply_source("grt", paper, 0.005), nullptr);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not available yet"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_reply_source("table:", paper, 0.005), InputError);
}

TEST(CellPing, RoundTripIsTwiceOneWayPlusTurnaroundAndNoiseIsPerPosition) {
  const Scenario paper = load_scenario("paper");
  const auto source = make_reply_source("exact", paper, 0.005);
  PingSettings s;
  s.turnaround_s = {0.01};
  const CellPing p = make_cell_ping(*source, s, Vec3(30, 40, 10));
  EXPECT_NEAR(p.ping.twtt_s[0], 2 * 50.0 / 1535.0 + 0.01, 1e-15);
  ASSERT_TRUE(p.ping.depth_m);
  EXPECT_EQ(*p.ping.depth_m, 10.0);
  s.noise_sigma_s = 1e-4;
  const CellPing a = make_cell_ping(*source, s, Vec3(30, 40, 10));
  const CellPing b = make_cell_ping(*source, s, Vec3(30, 40, 10));
  const CellPing c = make_cell_ping(*source, s, Vec3(30, 41, 10));
  EXPECT_EQ(a.ping.twtt_s, b.ping.twtt_s);
  EXPECT_NE(a.ping.twtt_s[0], p.ping.twtt_s[0]);
  PingSettings clean = s;
  clean.noise_sigma_s = 0.0;
  const double noise_here = a.ping.twtt_s[0] - p.ping.twtt_s[0];
  const double noise_there =
      c.ping.twtt_s[0] - make_cell_ping(*source, clean, Vec3(30, 41, 10)).ping.twtt_s[0];
  EXPECT_NE(noise_here, noise_there);  // each position draws its own noise
  s.give_depth = false;
  EXPECT_FALSE(make_cell_ping(*source, s, Vec3(30, 40, 10)).ping.depth_m);
}

CellResult cell(const SweepGrid& g, CellKey k, Verdict v, Attribution a) {
  CellResult c;
  c.key = k;
  c.x_m = g.x_centre(k);
  c.y_m = g.y_centre(k);
  c.verdict = v;
  c.attribution = a;
  c.err_m = kNaN;
  return c;
}

TEST(Regions, AreTouchingComponentsOfOneAttribution) {
  const SweepGrid g = SweepGrid::make(0, 0, 4, 4, 1, 0);
  std::vector<CellResult> cells;
  for (int ix = 0; ix < 4; ++ix) {
    for (int iy = 0; iy < 4; ++iy) {
      Verdict v = Verdict::kPass;
      Attribution a = Attribution::kNone;
      if ((ix == 0 && iy == 0) || (ix == 1 && iy == 0))
        v = Verdict::kNoFix, a = Attribution::kEstimatorDefect;
      if (ix == 2 && iy == 1)
        v = Verdict::kNoFix, a = Attribution::kEstimatorDefect;  // touches at a corner: merges
      if (ix == 3 && iy == 3) v = Verdict::kWrongFix, a = Attribution::kGeometryLimit;
      if (ix == 3 && iy == 2)
        v = Verdict::kWrongFix, a = Attribution::kSignal;  // touches, other cause
      cells.push_back(cell(g, {0, ix, iy}, v, a));
    }
  }
  const auto regions = find_regions(g, cells);
  ASSERT_EQ(regions.size(), 3u);
  EXPECT_EQ(regions[0].attribution, Attribution::kEstimatorDefect);
  EXPECT_DOUBLE_EQ(regions[0].area_m2, 3.0);
  EXPECT_EQ(regions[0].bbox_m, (std::array<double, 4>{0, 0, 3, 2}));
  EXPECT_EQ(regions[0].verdict_counts[static_cast<int>(Verdict::kNoFix)], 3);
  EXPECT_EQ(regions[1].attribution, Attribution::kSignal);
  EXPECT_EQ(regions[2].attribution, Attribution::kGeometryLimit);
  EXPECT_EQ(regions[0].name(), "R1");
  // The outline: the perimeters of the 2 x 1 block and of the corner cell,
  // the side they share left out (a corner is no side).
  double length = 0;
  for (const auto& seg : region_outline(g, cells, regions[0])) {
    length += std::hypot(seg[2] - seg[0], seg[3] - seg[1]);
  }
  EXPECT_DOUBLE_EQ(length, 10.0);
}

TEST(Regions, ConnectAcrossRefinementLevelsAndPickTheWorstCell) {
  // A base cell refined 3 x 3 next to an unrefined failing base cell.
  const SweepGrid g = SweepGrid::make(0, 0, 2, 1, 1, 1);
  std::vector<CellResult> cells;
  cells.push_back(cell(g, {0, 1, 0}, Verdict::kNoFix, Attribution::kEstimatorDefect));
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      // Only the right-hand column of the refined cell fails: it touches cell (0,1,0).
      const bool fails = a == 2;
      cells.push_back(cell(g, {1, a, b}, fails ? Verdict::kCrash : Verdict::kPass,
                           fails ? Attribution::kEstimatorDefect : Attribution::kNone));
    }
  }
  const auto regions = find_regions(g, cells);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].area_m2, 1.0 + 3.0 / 9.0, 1e-12);
  EXPECT_NEAR(regions[0].bbox_m[0], 2.0 / 3.0, 1e-12);
  EXPECT_EQ(regions[0].cells.size(), 4u);
  EXPECT_EQ(cells[regions[0].worst_cell].verdict, Verdict::kCrash);  // crash outranks no-fix
  // Outline across levels: the union is the rectangle [2/3, 2] x [0, 1].
  double length = 0;
  for (const auto& seg : region_outline(g, cells, regions[0])) {
    length += std::hypot(seg[2] - seg[0], seg[3] - seg[1]);
  }
  EXPECT_NEAR(length, 2 * (4.0 / 3.0 + 1.0), 1e-12);
}

}  // namespace
}  // namespace lblcheck::sweep
