// The battery finds each planted defect, in the check where it is planted,
// and only there: run as functions against the broken estimators.
#include <gtest/gtest.h>
#include <sys/time.h>

#include <csignal>
#include <cstdlib>

#include "lblcheck/conformance/gtest.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/in_process_options.h"

namespace lblcheck {
namespace {

using conformance::failing_checks;
using conformance::run_check;
using Names = std::vector<std::string>;

using test_support::in_process;

constexpr const char* kWholeFixAtThreePlaces =
    "the whole fix: z is the depth reading, no false flag, used beacons replied";
constexpr const char* kLateReply =
    "one reply late by 10 ms: declined, flagged OUTLIER, robust, or least squares";
constexpr const char* kNoise =
    "noisy replies: error and covariance consistent with the Cramer-Rao bound";
constexpr const char* kTrack =
    "fixes return 3 pings after a dropout streak; reset() repeats the track";

TEST(ConformanceDetectsDefects, PaperLikeFailsOnlyWhereItsCentralHoleIs) {
  EXPECT_EQ(
      failing_checks("builtin:paper-like"),
      (Names{"exact fix at the centre", "exact fix on a 2 m grid over the square",
             // with beacon 2 silent the hole moves to the centroid of 1, 3, 4
             "exact fix with one beacon silent", kWholeFixAtThreePlaces, kLateReply, kNoise}));
  const conformance::CheckResult centre =
      run_check("exact fix at the centre", "builtin:paper-like");
  EXPECT_NE(centre.detail.find("stalled"), std::string::npos) << centre.detail;
}

TEST(ConformanceDetectsDefects, PaperLikeWithoutItsStallDetectorStillHasNoConsistencyCheck) {
  // Its second defect, which the single-defect battery of old passed: one late
  // reply is absorbed into a silent fix metres off, though the residuals show it.
  EstimatorOptions stall_detector_off;
  stall_detector_off.options = {{"stall_threshold_m", "0"}};
  EXPECT_EQ(failing_checks("builtin:paper-like", stall_detector_off), (Names{kLateReply}));
  const conformance::CheckResult late =
      run_check(kLateReply, "builtin:paper-like", stall_detector_off);
  EXPECT_NE(late.detail.find("SILENT_OUTLIER"), std::string::npos) << late.detail;
}

TEST(ConformanceDetectsDefects, NanOnDiagonalFailsOnTheDiagonalAsAContractViolation) {
  EXPECT_EQ(failing_checks(test_plugins::kNanOnDiagonal, in_process()),
            (Names{"exact fix at the centre", "exact fix near beacon 1", "exact fix near beacon 3",
                   "exact fix on a 2 m grid over the square", kWholeFixAtThreePlaces, kNoise}));
  const conformance::CheckResult centre =
      run_check("exact fix at the centre", test_plugins::kNanOnDiagonal, in_process());
  EXPECT_NE(centre.detail.find("non-finite position"), std::string::npos) << centre.detail;
}

TEST(ConformanceDetectsDefects, MirrorPickFailsNorthOf70m) {
  EXPECT_EQ(failing_checks(test_plugins::kMirrorPick, in_process()),
            (Names{"exact fix near beacon 3", "exact fix near beacon 4",
                   "exact fix on baseline 2-3", "exact fix on baseline 3-4",
                   "exact fix on baseline 4-1", "exact fix outside the square",
                   "exact fix at random points", "exact fix on a 2 m grid over the square",
                   "translation by 500 km, 4000 km moves the fix with it", kTrack}));
  const conformance::CheckResult beacon3 =
      run_check("exact fix near beacon 3", test_plugins::kMirrorPick, in_process());
  EXPECT_NE(beacon3.detail.find("OK at (99.500, -99.500"), std::string::npos) << beacon3.detail;
}

TEST(ConformanceDetectsDefects, HardcodedSoundSpeedPassesTheCentreAndFailsElsewhere) {
  const Names failed = failing_checks(test_plugins::kHardcodedSoundSpeed, in_process());
  Names expected;
  for (const std::string& name : conformance::conformance_check_names())
    if ((name.starts_with("exact fix") && name != "exact fix at the centre") ||
        name == "translation by 500 km, 4000 km moves the fix with it" ||
        name == "the configured sound speed is used" ||
        name == "the turnaround delay is honoured" ||
        name == "each beacon's own turnaround delay is honoured")
      expected.push_back(name);
  // Every whole-fix check but the time one: wrong ranges are wrong at any time.
  for (const std::string& name : conformance::conformance_check_names())
    if (name.starts_with("the whole fix") || name.starts_with("one reply late") ||
        name.starts_with("no depth") || name.starts_with("a prior") ||
        name.starts_with("replies that meet nowhere") || name.starts_with("noisy replies") ||
        name.starts_with("fixes return"))
      expected.push_back(name);
  EXPECT_EQ(failed, expected);
}

TEST(ConformanceDetectsDefects, SingleTurnaroundFailsOnlyWhereTranspondersDiffer) {
  EXPECT_EQ(failing_checks(test_plugins::kSingleTurnaround, in_process()),
            (Names{"each beacon's own turnaround delay is honoured"}));
  LBLCHECK_EXPECT_CHECK_PASSES("each beacon's own turnaround delay is honoured",
                               "builtin:reference");
  LBLCHECK_EXPECT_CHECK_PASSES("each beacon's own turnaround delay is honoured",
                               test_plugins::kCarefulLm, in_process());
}

TEST(ConformanceDetectsDefects, GivingUpToAFlaggedStartPointFailsOnlyWhereRepliesMeetNowhere) {
  // Every other check has replies that meet in one place (exact, noisy
  // within their noise, or one outlier it sets aside correctly).
  EXPECT_EQ(failing_checks(test_plugins::kGivesUpFlagged, in_process()),
            (Names{"replies that meet nowhere: the truth, least squares, or the answer to the "
                   "replies kept"}));
}

TEST(ConformanceDetectsDefects, CrashNearBeaconDiesNearBeacon1Only) {
  LBLCHECK_EXPECT_CHECK_PASSES("exact fix near beacon 3", test_plugins::kCrashNearBeacon,
                               in_process());
  EXPECT_DEATH(run_check("exact fix near beacon 1", test_plugins::kCrashNearBeacon, in_process()),
               "");
}

TEST(ConformanceDetectsDefects, HangInBoxHangsOnTheGridThatCrossesItsBox) {
  LBLCHECK_EXPECT_CHECK_PASSES("exact fix at the centre", test_plugins::kHangInBox, in_process());
  // In-process a hang is forever: an alarm ends the child. (The isolated
  // transport turns the same hang into a TIMEOUT outcome.)
  EXPECT_EXIT(
      {
        itimerval alarm_in{};
        alarm_in.it_value.tv_sec = 1;
        setitimer(ITIMER_REAL, &alarm_in, nullptr);
        run_check("exact fix on a 2 m grid over the square", test_plugins::kHangInBox,
                  in_process());
        std::exit(0);
      },
      ::testing::KilledBySignal(SIGALRM), "");
}

}  // namespace
}  // namespace lblcheck
