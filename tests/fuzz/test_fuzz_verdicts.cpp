// The properties that judge the whole fix (z, flags, covariance, ambiguity)
// and what estimators depend on (priors, solves without depth, time,
// sequences): each planted defect of tests/estimators/broken/ is found by
// its property, with the finding that names it, in a bounded deterministic
// run; the control (the reference as a plugin) passes the very same run.
// Each test also asserts the loophole the defect used to slip through, so
// that the finding is new information and not a restatement of an old one.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.h"
#include "fuzz/fuzz_runner.h"
#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/properties.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/scratch_dir.h"

using namespace lblcheck;
using namespace lblcheck::fuzz;

namespace {

FuzzOptions run_options(const std::string& spec, Property p, const std::string& name,
                        int64_t cases) {
  FuzzOptions o;
  o.estimator_spec = spec;
  o.in_process = true;
  o.properties = {p};
  o.max_cases = cases;
  o.seed = 7;
  o.out_dir = test_support::fresh_scratch_dir("fuzz_verdicts_" + name);
  return o;
}

void log_nothing(const std::string&) {}

// Runs `p` on the defect and on the control with the same cases: the defect
// gives exactly the expected finding (once), the control nothing.
FailureRecord expect_found(const std::string& defect, Property p, const std::string& finding,
                           int64_t cases) {
  const FuzzReport control = run_fuzz(
      run_options(test_plugins::kReferencePlugin, p, finding + "_control", cases), log_nothing);
  for (const FailureRecord& f : control.failures)
    ADD_FAILURE() << "control flagged: " << f.signature << ": " << f.result.detail;
  EXPECT_GT(control.stats.at(p).passed, cases / 10) << "the property was exercised";
  const FuzzReport found = run_fuzz(run_options(defect, p, finding, cases), log_nothing);
  EXPECT_FALSE(found.failures.empty()) << defect << " passed " << to_string(p);
  FailureRecord first;
  bool seen = false;
  for (const FailureRecord& f : found.failures) {
    EXPECT_EQ(f.result.finding, finding) << f.signature << ": " << f.result.detail;
    if (!seen) first = f, seen = true;
  }
  return first;
}

}  // namespace

TEST(FuzzVerdicts, ChattyReasonIsNotAFlag) {
  const FailureRecord f =
      expect_found(test_plugins::kChattyNaiveSolver, Property::kOutlier, "SILENT_OUTLIER", 300);
  // The loophole: a reason text on every fix used to count as "flagged".
  EXPECT_NE(f.result.reason.find("converged in"), std::string::npos);
  EXPECT_EQ(f.result.flags & kFlagOutlier, 0u);
}

TEST(FuzzVerdicts, DepthOfTheFixIsJudged) {
  const FailureRecord f =
      expect_found(test_plugins::kSurfaceDepth, Property::kExact, "WRONG_DEPTH", 100);
  // The loophole: the horizontal fix is right, which is all that was judged.
  EXPECT_LT((f.result.fix_end_m - f.result.truth_end_m).head<2>().norm(), 0.01);
  EXPECT_EQ(f.result.fix_end_m.z(), 0.0);
}

TEST(FuzzVerdicts, CovarianceBelowTheBoundIsOverconfident) {
  const FailureRecord f =
      expect_found(test_plugins::kPlaceholderCovariance, Property::kNoise, "OVERCONFIDENT", 200);
  EXPECT_EQ(f.result.config.timing_sigma_s > 0.0, true) << "the noise is stated to the estimator";
}

TEST(FuzzVerdicts, WrongMirrorRootWithoutTheFlag) {
  const FailureRecord f = expect_found(test_plugins::kDeepRootUnflagged, Property::kNoDepth,
                                       "UNFLAGGED_AMBIGUITY", 300);
  EXPECT_EQ(f.signature, "no-depth/UNFLAGGED_AMBIGUITY/mirror");
  EXPECT_FALSE(f.result.ping.depth_m.has_value());
  // Above the beacons' plane, fixed below it.
  EXPECT_LT(f.result.truth_end_m.z(), f.result.config.beacons[0].pos_end_m.z());
  EXPECT_GT(f.result.fix_end_m.z(), f.result.config.beacons[0].pos_end_m.z());
}

TEST(FuzzVerdicts, PriorMustNotOutvoteTheBeacons) {
  const FailureRecord f =
      expect_found(test_plugins::kPriorPicksRoot, Property::kPrior, "WRONG_FIX", 300);
  EXPECT_EQ(f.result.shape, "mirror");
  ASSERT_TRUE(f.result.ping.prior_pos_end_m.has_value()) << "found only because priors are sent";
}

TEST(FuzzVerdicts, LongUptimeBreaksAFloatClock) {
  const FailureRecord f =
      expect_found(test_plugins::kFloatTimeGate, Property::kTimeInvariance, "NOT_INVARIANT", 60);
  EXPECT_GE(f.result.ping.t_s, 1e6);
  EXPECT_FALSE(f.result.earlier_pings.empty()) << "the sequence is in the reproducer";
}

TEST(FuzzVerdicts, FixesMustReturnAfterADropoutStreak) {
  const FailureRecord f =
      expect_found(test_plugins::kStickyGate, Property::kSequence, "NOT_RECOVERED", 120);
  EXPECT_GT(f.result.earlier_pings.size(), 3u);
}

TEST(FuzzVerdicts, OneDelayForAllTranspondersIsCaughtWhereTheyDiffer) {
  // The loophole: every case of one delay for all (the turnaround gene
  // alone, the battery's own turnaround check) passes it. Where they differ
  // its ranges are wrong: a wrong fix, or (its outlier logic seeing ranges
  // that fit nowhere) a decline owed no excuse, as the replies are exact.
  const FuzzReport control = run_fuzz(
      run_options(test_plugins::kReferencePlugin, Property::kExact, "one_delay_control", 200),
      log_nothing);
  EXPECT_TRUE(control.failures.empty());
  const FuzzReport found =
      run_fuzz(run_options(test_plugins::kSingleTurnaround, Property::kExact, "one_delay", 200),
               log_nothing);
  ASSERT_FALSE(found.failures.empty());
  for (const FailureRecord& each : found.failures)
    EXPECT_TRUE(each.result.finding == "WRONG_FIX" || each.result.finding == "NO_FIX")
        << each.signature << ": " << each.result.detail;
  const FailureRecord& f = found.failures.front();
  // Shrinking cannot take the transponders' spread away: without it the
  // defect is gone; the reproducer replays each beacon's delay.
  EXPECT_GT(f.genome.at(conformance::kTurnaroundSpreadS), 0.0);
  bool differ = false;
  for (const Beacon& b : f.result.config.beacons)
    differ = differ ||
             b.turnaround_s.value_or(f.result.config.turnaround_s) != f.result.config.turnaround_s;
  EXPECT_TRUE(differ) << "the shrunk case's beacons have their own delays";
}

TEST(FuzzVerdicts, AnOutlierFlagIsNoExcuseForAPositionTheRepliesDoNotGive) {
  // The loophole: on replies that do not meet (a moving vehicle), a fix
  // flagged OUTLIER passed wherever it was. It must now be the answer to the
  // replies it kept; the centroid this plugin gives up to is not.
  const FailureRecord f =
      expect_found(test_plugins::kGivesUpFlagged, Property::kExact, "WRONG_FIX", 300);
  EXPECT_TRUE(conformance::build_case(f.genome).inexact()) << "only inexact replies show it";
}

TEST(FuzzVerdicts, ClocksThatDisagreeShowTheSameDefectAtRest) {
  // One-way ranging, the vehicle at rest: its clock 1 ms ahead, the beacons'
  // up to 0.3 ms either way. The replies meet nowhere; the gave-up centroid
  // is caught, the reference and careful_lm (least squares) are not.
  conformance::Genome g = conformance::nominal_genome();
  g[conformance::kOneWay] = 1;
  g[conformance::kVehicleClockOffsetS] = 1e-3;
  g[conformance::kBeaconClockOffsetS] = 3e-4;
  g[conformance::kVehicleU] = 0.3;
  g[conformance::kVehicleV] = 0.7;
  ASSERT_TRUE(conformance::build_case(g).inexact());
  EstimatorOptions in_process;
  in_process.in_process = true;
  const conformance::PropertyTolerances tol;
  auto broken = open_estimator(test_plugins::kGivesUpFlagged, in_process);
  const PropertyResult r = conformance::check_property(Property::kExact, *broken, g, tol);
  EXPECT_EQ(r.status, CaseStatus::kFail) << r.detail;
  EXPECT_EQ(r.finding, "WRONG_FIX") << r.detail;
  EXPECT_NE(r.detail.find("one-way"), std::string::npos) << r.detail;
  for (const std::string& control :
       {std::string("builtin:reference"), std::string(test_plugins::kCarefulLm)}) {
    auto client = open_estimator(control, in_process);
    const PropertyResult ok = conformance::check_property(Property::kExact, *client, g, tol);
    EXPECT_EQ(ok.status, CaseStatus::kPass) << control << ": " << ok.finding << " " << ok.detail;
  }
  // With the clocks perfect, the same one-way case is exact and all pass.
  g[conformance::kVehicleClockOffsetS] = 0;
  g[conformance::kBeaconClockOffsetS] = 0;
  EXPECT_FALSE(conformance::build_case(g).inexact());
  EXPECT_EQ(conformance::check_property(Property::kExact, *broken, g, tol).status,
            CaseStatus::kPass);
}

TEST(FuzzVerdicts, OneDefectEverywhereGivesOneSignature) {
  FuzzOptions o = run_options(test_plugins::kShortRanges, Property::kExact, "short", 300);
  const FuzzReport r = run_fuzz(o, log_nothing);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].signature, "exact/WRONG_FIX/off");
  EXPECT_GT(r.stats.at(Property::kExact).failed, 20) << "it showed in many places";
}

TEST(FuzzVerdicts, DistinctDefectsKeepDistinctSignatures) {
  // mirror_pick (a mirrored root north of y = 70 m) and short_ranges (0.3 m
  // everywhere) fail the same property with the same outcome; the shape of
  // the error tells them apart, and shrinking keeps each to its own.
  const FuzzReport mirror = run_fuzz(
      run_options(test_plugins::kMirrorPick, Property::kExact, "mirror_sig", 300), log_nothing);
  ASSERT_EQ(mirror.failures.size(), 1u);
  EXPECT_EQ(mirror.failures[0].signature, "exact/WRONG_FIX/mirror");
}

TEST(FuzzVerdicts, MaxCasesIgnoresTheClock) {
  FuzzOptions o = run_options("builtin:paper-like", Property::kExact, "clock", 200);
  o.time_budget_s = 1e-9;    // would stop a clocked run at once
  o.shrink_budget_s = 1e-9;  // would stop clocked shrinking at once
  const FuzzReport a = run_fuzz(o, log_nothing);
  EXPECT_EQ(a.cases, 200);
  ASSERT_FALSE(a.failures.empty());
  EXPECT_GT(a.failures[0].shrink_steps, 0);
}

namespace {

// A stand-in estimator whose configure() fails the way a transport reports it.
class FailingSetup : public EstimatorClient {
 public:
  explicit FailingSetup(EstimatorSetupFailure::Kind kind) : kind_(kind) {}
  void configure(const LblConfig&) override { throw EstimatorSetupFailure(kind_, "planted"); }
  void reset() override {}
  FixOutcome fix(const Ping&) override { return {}; }
  std::string describe() const override { return "failing-setup"; }

 private:
  EstimatorSetupFailure::Kind kind_;
};

Genome five_beacon_genome() {
  Genome g = nominal_genome();
  g[kBeaconCount] = 5;
  return g;
}

}  // namespace

TEST(FuzzVerdicts, CrashInCreateIsADefectNotARefusal) {
  FailingSetup crashing(EstimatorSetupFailure::Kind::kCrashed);
  const PropertyResult r = guarded_check(Property::kBadInput, crashing, five_beacon_genome(), {});
  EXPECT_EQ(r.status, CaseStatus::kFail);
  EXPECT_EQ(r.finding, "CRASH");
  // Whatever property met it: one signature for one defect.
  EXPECT_EQ(failure_signature(Property::kBadInput, r), "create/CRASH");
  EXPECT_EQ(failure_signature(Property::kSequence, r), "create/CRASH");
  FailingSetup hanging(EstimatorSetupFailure::Kind::kTimedOut);
  EXPECT_EQ(guarded_check(Property::kExact, hanging, five_beacon_genome(), {}).finding, "TIMEOUT");
}

TEST(FuzzVerdicts, RefusedLayoutIsACapabilityLimitExceptThePapers) {
  FailingSetup refusing(EstimatorSetupFailure::Kind::kRefused);
  const PropertyResult limit = guarded_check(Property::kExact, refusing, five_beacon_genome(), {});
  EXPECT_EQ(limit.status, CaseStatus::kDiscard);
  EXPECT_EQ(limit.capability_limit, "refuses layouts of 5 beacons");
  const PropertyResult paper = guarded_check(Property::kExact, refusing, nominal_genome(), {});
  EXPECT_EQ(paper.status, CaseStatus::kFail);
  EXPECT_EQ(paper.finding, "REFUSED_PAPER_LAYOUT");
}

namespace {

// Always the same position, always flagged AMBIGUOUS: the flag must not buy
// a sloppy fix a pass.
class FlagsEverything : public EstimatorClient {
 public:
  explicit FlagsEverything(Vec3 at) : at_(std::move(at)) {}
  void configure(const LblConfig&) override {}
  void reset() override {}
  FixOutcome fix(const Ping&) override {
    FixOutcome f;
    f.kind = FixKind::kOk;
    f.pos_end_m = at_;
    f.flags = kFlagAmbiguous;
    return f;
  }
  std::string describe() const override { return "flags-everything"; }

 private:
  Vec3 at_;
};

}  // namespace

TEST(FuzzVerdicts, AnAmbiguousFlagExcusesOnlyAnotherRoot) {
  Genome centre = nominal_genome();
  centre[kVehicleKind] = 4;  // (50, 50, 10) in the paper's square
  FlagsEverything sloppy(Vec3(50.03, 50.0, 10.0));
  const PropertyResult r = check_property(Property::kExact, sloppy, centre, {});
  EXPECT_EQ(r.status, CaseStatus::kFail);
  EXPECT_EQ(r.finding, "WRONG_FIX");
  FlagsEverything exact(Vec3(50.0, 50.0, 10.0));
  EXPECT_EQ(check_property(Property::kExact, exact, centre, {}).finding, "FALSE_FLAG")
      << "a square is nowhere near a line: nothing is ambiguous there";
}

TEST(FuzzVerdicts, OldGenomesReadWithNominalAppendedGenes) {
  Genome g;
  ASSERT_TRUE(
      genome_from_text("0,4,100,10,0,0,4,0.5,0.5,10,1535,0,0,0,0,1e-05,0,0,0.005,0,0,0,0", &g));
  ASSERT_EQ(g.size(), static_cast<size_t>(kGeneCount));
  EXPECT_EQ(g[kPriorKind], gene_spec(kPriorKind).nominal);
  EXPECT_EQ(g[kStreakLength], gene_spec(kStreakLength).nominal);
}
