// `lblcheck fuzz` against estimators with known planted defects: the
// reference passes every property; paper-like and each broken plugin has its
// defect found within a small budget, at the planted place, and the written
// reproducer replays the failure.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "fuzz/fuzz_runner.h"
#include "fuzz/reproducer.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

using namespace lblcheck;
using namespace lblcheck::fuzz;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  return test_support::fresh_scratch_dir("fuzz_test_" + name);
}

FuzzOptions options_for(const std::string& spec, const std::string& name) {
  FuzzOptions o;
  o.estimator_spec = spec;
  o.out_dir = fresh_dir(name);
  o.time_budget_s = 20.0;  // a bound, not a target: the tests stop at the first failure
  o.stop_at_first = true;
  o.seed = 1;
  return o;
}

const FailureRecord& only_failure(const FuzzReport& r) {
  EXPECT_EQ(r.failures.size(), 1u);
  return r.failures.front();
}

std::unique_ptr<EstimatorClient> open_for(const FuzzOptions& o) {
  EstimatorOptions eo;
  eo.fix_timeout_s = o.fix_timeout_s;
  eo.in_process = o.in_process;
  return open_estimator(o.estimator_spec, eo);
}

void log_nothing(const std::string&) {}

}  // namespace

RC_GTEST_PROP(FuzzReference, EveryPropertyHoldsOnRandomCases, (uint64_t seed)) {
  static auto client = open_estimator("builtin:reference", {});
  const Genome g = random_genome(seed);
  for (Property p : all_properties()) {
    const PropertyResult r = check_property(p, *client, g, {});
    RC_ASSERT_FALSE(r.status == CaseStatus::kFail);
  }
}

// The findings of earlier nightly runs against builtin:reference, kept as
// regressions (genomes from the reproducers' first line). Each was a flaw of
// the harness or of the reference, not of the geometry:
// - a vehicle 2 mm from a beacon: the noise made reply times negative (the
//   property now discards cases whose replies are within 6 sigma of zero);
// - near-beacon second minima on thin layouts (the reference and the
//   benchmark now start from the reflections across each beacon's parallel);
// - a late reply 1.2 m from a beacon leaving a local minimum the reference
//   stopped in, costlier than the global least-squares one (the reference now
//   also starts from every leave-one-out closed form);
// - a vehicle 5 cm from the middle beacon of three nearly on a line, where
//   the mirror root lies on that beacon's tiny range circle: the reference
//   now tries every thin-layout start before calling a fix unique.
TEST(FuzzReference, EarlierNightlyFindingsStayFixed) {
  auto client = open_estimator("builtin:reference", {});
  struct Finding {
    Property property;
    const char* genome;
    CaseStatus expected;
  };
  const Finding findings[] = {
      {Property::kNoise, "2,7,100,10,0,0,4,0.5,0.5,10,1535,0,0,0,0,1e-05,0,0,0.005,0,0,0,0",
       CaseStatus::kDiscard},
      {Property::kNoise,
       "2,7,100,10,0,448480,0,0.33698361317454417,0.0048623906453429955,10,1535,0,0,0,0,1e-05,0,"
       "0,0.005,0,0,0,0",
       CaseStatus::kPass},
      {Property::kNoise,
       "2,8,100,10,0.5036438254889264,286361,0,0.011778827421964344,0.09945529320468727,10,1535,"
       "0,0,0,0,8.63145876460081e-05,0,0,0.005,0,0,0,0",
       CaseStatus::kPass},
      {Property::kOutlier,
       "2,8,100,10,0.15054126169606974,673143,2,0.5,0.3289870222469451,10,1535,0,0,0,0,1e-05,0,"
       "2,0.0024732600725806257,0,0,0,0",
       CaseStatus::kPass},
      {Property::kOutlier,
       "1,4,100,10,0,799181,2,0.2731893279166385,0.015065016493260752,10,1535,0,0,0,0,1e-05,0,0,"
       "0.005,0,0,0,0,0,0,0.5,0,0,0,5,3",
       CaseStatus::kPass},
      {Property::kPrior,
       "2,3,100,10,0,0,0,0.5,0.5,10,1535,0,0,0,0,1e-05,0,0,0.005,0,0,0,0,0,5,0.5,0,0,0,5,3",
       CaseStatus::kPass},
      // Two of five beacons silent leave three nearly on a line: the reference's
      // AMBIGUOUS flag is no false flag (judged on the beacons that replied).
      {Property::kReplyCount,
       "0,5,100,10,0.15015796961128758,210043,4,0.5,0.5,10,1468.1637102324062,0,0,0,0,1e-05,2,0,"
       "0.005,0,2,0,0,0,0,0.5,0,0,0,5,3",
       CaseStatus::kPass},
      // A track past three beacons nearly on a line, its dead reckoning drifting:
      // the reference takes the mirror root nearer the prior, flagged, where
      // the oracle (at its own noise level) found one answer.
      {Property::kSequence,
       "2,4,100,10,0.07157621480376353,71384,2,0.11427946469372419,0.7208177454131665,10,"
       "1435.5236641071197,0,0,0,0,1e-05,0,0,0.005,0,0,0,0,0,1,0.5,0,0,0,5,3",
       CaseStatus::kPass},
      // A flagged root 24 cm from the truth on a near beacon's range circle,
      // nearer a prior 5 m off: another root, and said so.
      {Property::kPrior,
       "2,7,100,10,0,551193,2,0.2157848382821479,0.5255208266028664,10,1535,"
       "0,0,0,0,1e-05,0,0,0.005,0,0,0,0,0,2,0.4982317759252113,0,0,0,5,3",
       CaseStatus::kPass},
      // An unconverged mirror solve is no root: the reference keeps the fix it
      // converged to instead of one stopped 10 cm short on a flat valley.
      {Property::kSequence,
       "2,8,2004.8741642836374,10,0,571118,4,0.5,0.5,89.62210922407785,1535,0,"
       "0,0,0,1e-05,0,0,0.005,0,0,0,0,0,1,0.5,0,-1.2168780438168554,0,10,3",
       CaseStatus::kPass},
      // Noise on a near-line layout: fixes flagged AMBIGUOUS jump between the
      // roots, which their covariance does not claim to cover (out of the NEES).
      {Property::kNoise,
       "2,4,100,10,0.16105567557693246,585094,0,0.23650617498830262,0.5,10,1548.9547682658642,0,"
       "0,0,0,8.988702817259123e-05,0,0,0.005,0,0,0,768057,15.759784361546853,0,0.5,0,0,0,5,3",
       CaseStatus::kPass},
      // A late reply on a flat valley: the reference's fix costs 5e-6 m^2 more
      // than the optimum, far below one range variance: as good as least squares.
      {Property::kOutlier,
       "2,4,100,37.461728299079276,0.9323627953221862,474582,3,0.006686185228081509,0.5,10,"
       "1487.902417602462,0,0,0,0,1e-05,0,3,0.002552231883095459,0,0,0,0,0,0,0.5,0,0,0,5,3",
       CaseStatus::kPass},
      // The same 1.3 cm from the beacon: two roots 2.6 cm apart are two roots.
      {Property::kPrior,
       "2,3,100,10,0,355987,0,0.5,0.5,10,1535,0,0,0,0,1e-05,0,0,0.005,0,0,0,0,0,2,"
       "0.5026430240948769,0,0,0,5,3",
       CaseStatus::kPass},
  };
  for (const Finding& f : findings) {
    Genome g;
    ASSERT_TRUE(genome_from_text(f.genome, &g)) << f.genome;
    const PropertyResult r = check_property(f.property, *client, g, {});
    EXPECT_EQ(static_cast<int>(r.status), static_cast<int>(f.expected))
        << to_string(f.property) << " " << f.genome << ": " << r.detail;
  }
}

TEST(FuzzReference, RunWithEveryPropertyFindsNothing) {
  FuzzOptions o = options_for("builtin:reference", "reference");
  o.stop_at_first = false;
  o.max_cases = 800;
  const FuzzReport r = run_fuzz(o, log_nothing);
  for (const auto& f : r.failures) ADD_FAILURE() << f.signature << ": " << f.result.detail;
  EXPECT_EQ(r.cases, 800);
  // Properties that depend on geometry were exercised, not all discarded.
  EXPECT_GT(r.stats.at(Property::kExact).passed, 50);
  EXPECT_GT(r.stats.at(Property::kReplyCount).passed, 50);
}

TEST(FuzzRunner, SameSeedSameCasesAndFailures) {
  FuzzOptions o = options_for("builtin:paper-like", "determinism-a");
  o.stop_at_first = false;
  o.max_cases = 300;
  o.properties = {Property::kExact};
  const FuzzReport a = run_fuzz(o, log_nothing);
  o.out_dir = fresh_dir("determinism-b");
  const FuzzReport b = run_fuzz(o, log_nothing);
  ASSERT_EQ(a.failures.size(), b.failures.size());
  for (size_t i = 0; i < a.failures.size(); ++i) {
    EXPECT_EQ(a.failures[i].signature, b.failures[i].signature);
    EXPECT_EQ(a.failures[i].genome, b.failures[i].genome);
  }
  EXPECT_EQ(a.stats.at(Property::kExact).passed, b.stats.at(Property::kExact).passed);
}

TEST(FuzzPaperLike, NoFixAtTheCentreFoundShrunkAndReplayed) {
  FuzzOptions o = options_for("builtin:paper-like", "paper-like");
  o.properties = {Property::kExact};
  const fs::path corpus = o.out_dir / "corpus";
  o.corpus_dir = corpus;
  const FuzzReport r = run_fuzz(o, log_nothing);
  const FailureRecord& f = only_failure(r);
  EXPECT_EQ(f.result.outcome, FixKind::kNoFix);
  EXPECT_FALSE(f.known);
  // Shrunk to the paper's square, at its centre (the planted disc of NO_FIX).
  ASSERT_EQ(f.result.config.beacons.size(), 4u);
  EXPECT_NEAR(f.result.config.beacons[2].pos_end_m.x(), 100.0, 1e-9);
  EXPECT_LT((f.result.truth_end_m.head<2>() - Eigen::Vector2d(50, 50)).norm(), 10.0);
  EXPECT_NE(f.command.find("--replay"), std::string::npos);
  ASSERT_TRUE(fs::exists(f.reproducer));
  auto client = open_for(o);
  const ReplayOutcome again = replay_reproducer(f.reproducer, *client, o.tolerances);
  EXPECT_EQ(again.result.status, CaseStatus::kFail);
  EXPECT_EQ(again.signature, f.signature);
  // The reference passes the same reproducer.
  auto reference = open_estimator("builtin:reference", {});
  EXPECT_EQ(replay_reproducer(f.reproducer, *reference, o.tolerances).result.status,
            CaseStatus::kPass);
  // Next run: the corpus is replayed first and the failure is known, not new.
  o.out_dir = fresh_dir("paper-like-2");
  o.corpus_dir = corpus;
  const FuzzReport second = run_fuzz(o, log_nothing);
  EXPECT_EQ(second.corpus_replayed, 1);
  EXPECT_EQ(second.corpus_still_failing, 1);
  ASSERT_FALSE(second.failures.empty());
  EXPECT_TRUE(second.failures.front().known);
}

TEST(FuzzPaperLike, NightlyReportMarksNewAndKnown) {
  FuzzOptions o = options_for("builtin:paper-like", "nightly");
  o.properties = {Property::kExact, Property::kDeterminism};
  o.corpus_dir = o.out_dir / "corpus";
  const FuzzReport r = run_fuzz(o, log_nothing);
  write_fuzz_report(o, r, o.out_dir / "report");
  for (const char* file : {"index.html", "summary.json", "junit.xml"})
    EXPECT_TRUE(fs::exists(o.out_dir / "report" / file)) << file;
  std::ifstream in(o.out_dir / "report" / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"status\": \"new\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"passed\": false"), std::string::npos);
}

TEST(FuzzBrokenPlugins, NanOnDiagonal) {
  FuzzOptions o = options_for(test_plugins::kNanOnDiagonal, "nan");
  o.in_process = true;
  o.properties = {Property::kExact};
  const FuzzReport report = run_fuzz(o, log_nothing);  // kept: f refers into it
  const FailureRecord& f = only_failure(report);
  EXPECT_NE(f.signature.find("exact/"), std::string::npos);
  EXPECT_LT(std::fabs(f.result.truth_end_m.x() - f.result.truth_end_m.y()), 1.0);
  auto client = open_for(o);
  EXPECT_EQ(replay_reproducer(f.reproducer, *client, o.tolerances).result.status,
            CaseStatus::kFail);
}

TEST(FuzzBrokenPlugins, MirrorPickNorthOf70) {
  FuzzOptions o = options_for(test_plugins::kMirrorPick, "mirror");
  o.in_process = true;
  o.properties = {Property::kExact};
  const FuzzReport report = run_fuzz(o, log_nothing);  // kept: f refers into it
  const FailureRecord& f = only_failure(report);
  EXPECT_EQ(f.result.outcome, FixKind::kOk);
  EXPECT_GT(f.result.truth_end_m.y(), 70.0);
  EXPECT_NEAR(f.result.fix_end_m.y(), -f.result.truth_end_m.y(), 1e-3);
}

TEST(FuzzBrokenPlugins, HardcodedSoundSpeed) {
  FuzzOptions o = options_for(test_plugins::kHardcodedSoundSpeed, "sound-speed");
  o.in_process = true;
  o.properties = {Property::kExact};
  const FuzzReport report = run_fuzz(o, log_nothing);  // kept: f refers into it
  const FailureRecord& f = only_failure(report);
  EXPECT_EQ(f.result.outcome, FixKind::kOk);
  // Shrunk to the paper's 1535 m/s: the defect shows with the nominal speed.
  EXPECT_DOUBLE_EQ(f.result.config.sound_speed_mps, 1535.0);
}

TEST(FuzzBrokenPlugins, CrashNearBeaconIsolated) {
  FuzzOptions o = options_for(test_plugins::kCrashNearBeacon, "crash");
  o.fix_timeout_s = 2.0;
  o.properties = {Property::kExact};
  const FuzzReport report = run_fuzz(o, log_nothing);  // kept: f refers into it
  const FailureRecord& f = only_failure(report);
  EXPECT_EQ(f.result.outcome, FixKind::kCrash);
  const Vec3 b1 = f.result.config.beacons[0].pos_end_m;
  EXPECT_LT((f.result.truth_end_m - b1).head<2>().norm(), 3.5);
  auto client = open_for(o);
  EXPECT_EQ(replay_reproducer(f.reproducer, *client, o.tolerances).result.outcome, FixKind::kCrash);
}

TEST(FuzzBrokenPlugins, HangInBoxIsolatedWithShortTimeout) {
  FuzzOptions o = options_for(test_plugins::kHangInBox, "hang");
  o.fix_timeout_s = 0.3;
  o.shrink_budget_s = 3.0;
  o.properties = {Property::kExact};
  const FuzzReport report = run_fuzz(o, log_nothing);  // kept: f refers into it
  const FailureRecord& f = only_failure(report);
  EXPECT_EQ(f.result.outcome, FixKind::kTimeout);
  EXPECT_GE(f.result.truth_end_m.x(), 59.9);
  EXPECT_LE(f.result.truth_end_m.x(), 64.1);
  EXPECT_GE(f.result.truth_end_m.y(), 29.9);
  EXPECT_LE(f.result.truth_end_m.y(), 34.1);
}

TEST(FuzzCli, ReproducerReplaysThroughTheCli) {
  FuzzOptions o = options_for("builtin:paper-like", "cli");
  o.properties = {Property::kExact};
  const FuzzReport report = run_fuzz(o, log_nothing);  // kept: f refers into it
  const FailureRecord& f = only_failure(report);
  using test_support::run_cli;
  using test_support::RunResult;
  const std::string repro = f.reproducer.string();
  for (const auto& [args, code] : std::vector<std::pair<std::string, int>>{
           {"fuzz --estimator builtin:paper-like --replay " + repro, 1},
           {"fuzz --estimator builtin:reference --replay " + repro, 0},
           {"replay " + repro + " --estimator builtin:paper-like", 1},
           {"fuzz --estimator builtin:reference --properties nope -o " + o.out_dir.string(), 2},
           {"fuzz --estimator builtin:reference --max-cases 200 -o " + o.out_dir.string(), 0}}) {
    const RunResult r = run_cli(args, true);
    EXPECT_EQ(r.exit_code, code) << args << "\n" << r.output;
  }
}

TEST(FuzzCli, CtrlCEndsTheRunEarlyWithItsReport) {
  const fs::path d = fresh_dir("sigint");
  fs::create_directories(d / "corpus");
  const std::string log = (d / "log.txt").string();
  const pid_t pid = test_support::spawn_cli(
      {"fuzz", "--estimator", "builtin:paper-like", "--time-budget-s", "120", "--nightly",
       "--corpus", (d / "corpus").string(), "-o", (d / "out").string()},
      log);
  ASSERT_GT(pid, 0);
  // The first failure line comes from inside the run, after the handler is in
  // place (paper-like's central hole is found within a second).
  std::string text;
  for (int i = 0; i < 6000 && text.find("NEW FAIL") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream in(log);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_NE(text.find("NEW FAIL"), std::string::npos) << text;
  kill(pid, SIGINT);
  EXPECT_EQ(test_support::wait_cli(pid), 1) << "SIGINT is handled: exit 1, not killed";
  std::ifstream in(log);
  text.assign(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(text.find("interrupted after"), std::string::npos) << text;
  const std::string summary = [&] {
    std::ifstream s(d / "out" / "summary.json");
    return std::string(std::istreambuf_iterator<char>(s), {});
  }();
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(d / "out" / "index.html"));
  EXPECT_FALSE(fs::is_empty(d / "out" / "reproducers"));
}
