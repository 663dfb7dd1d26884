// One line enrols an estimator in the whole battery, from the installed kit.
#include <lblcheck/conformance/gtest.h>

LBLCHECK_CONFORMANCE_SUITE(Reference, "builtin:reference");

// The shared assertion: a planted defect the battery must find.
TEST(KitAssertions, TheBrokenExampleFailsTheTurnaroundCheck) {
  LBLCHECK_EXPECT_CHECK_FAILS("the turnaround delay is honoured", BROKEN_EXAMPLE_PATH);
  LBLCHECK_EXPECT_CHECK_PASSES("exact fix at the centre", BROKEN_EXAMPLE_PATH);
}
