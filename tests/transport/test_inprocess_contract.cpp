// A plugin that breaks the ABI contract in its fix gives an ERROR outcome
// saying how, never a position the harness would believe.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "tests/estimators/conformance_battery.h"
#include "transport/inprocess_client.h"

namespace lblcheck {
namespace {

enum class Misdeed {
  kNone,
  kOkWithoutPosition,
  kUnknownStatus,
  kNanPosition,
  kReturnMismatch,
  kUnterminatedReason,
  kPositionWithNoFix,
  kNanCovariance
};
Misdeed g_misdeed = Misdeed::kNone;
int g_instance = 0;

lblcheck_estimator* fake_create(const lblcheck_config*, char*, size_t) {
  return reinterpret_cast<lblcheck_estimator*>(&g_instance);
}
void fake_reset(lblcheck_estimator*) {}
void fake_destroy(lblcheck_estimator*) {}
int32_t fake_fix(lblcheck_estimator*, const lblcheck_ping*, lblcheck_fix* out) {
  out->status = LBLCHECK_OK;
  out->valid = 1;
  out->x_m = 1;
  out->y_m = 2;
  out->z_m = 3;
  switch (g_misdeed) {
    case Misdeed::kNone:
      break;
    case Misdeed::kOkWithoutPosition:
      out->valid = 0;
      break;
    case Misdeed::kUnknownStatus:
      out->status = 9;
      break;
    case Misdeed::kNanPosition:
      out->y_m = std::numeric_limits<double>::quiet_NaN();
      break;
    case Misdeed::kReturnMismatch:
      return LBLCHECK_NO_FIX;
    case Misdeed::kUnterminatedReason:
      std::memset(out->reason, 'r', LBLCHECK_REASON_LEN);
      break;
    case Misdeed::kPositionWithNoFix:
      out->status = LBLCHECK_NO_FIX;
      break;
    case Misdeed::kNanCovariance:
      out->has_covariance = 1;
      out->covariance[4] = std::numeric_limits<double>::infinity();
      break;
  }
  return out->status;
}

const lblcheck_estimator_api kFake = {sizeof(lblcheck_estimator_api),
                                      LBLCHECK_ABI_VERSION,
                                      "fake",
                                      "0",
                                      &fake_create,
                                      &fake_reset,
                                      &fake_fix,
                                      &fake_destroy};

FixOutcome fix_with(Misdeed misdeed) {
  g_misdeed = misdeed;
  InProcessClient client(&kFake, nullptr, "fake", {});
  client.configure(conformance::standard_config());
  return client.fix(conformance::exact_ping(conformance::standard_config(), Vec3(1, 2, 3)));
}

TEST(InProcessContract, AWellBehavedFakeGivesItsFix) {
  const FixOutcome fix = fix_with(Misdeed::kNone);
  EXPECT_EQ(fix.kind, FixKind::kOk);
  EXPECT_EQ(fix.pos_end_m, Vec3(1, 2, 3));
}

TEST(InProcessContract, EachViolationIsAnErrorThatSaysWhat) {
  const std::pair<Misdeed, const char*> cases[] = {
      {Misdeed::kOkWithoutPosition, "status OK without a position"},
      {Misdeed::kUnknownStatus, "unknown status 9"},
      {Misdeed::kNanPosition, "non-finite position"},
      {Misdeed::kReturnMismatch, "returned 1 but wrote status 0"},
      {Misdeed::kPositionWithNoFix, "a position with a status other than OK"},
      {Misdeed::kNanCovariance, "non-finite covariance"},
  };
  for (const auto& [misdeed, words] : cases) {
    const FixOutcome fix = fix_with(misdeed);
    EXPECT_EQ(fix.kind, FixKind::kError) << words;
    EXPECT_FALSE(fix.valid) << words;
    EXPECT_NE(fix.reason.find("contract violation"), std::string::npos) << fix.reason;
    EXPECT_NE(fix.reason.find(words), std::string::npos) << fix.reason;
  }
}

TEST(InProcessContract, AReasonWithoutItsNulIsReadWithinTheBuffer) {
  const FixOutcome fix = fix_with(Misdeed::kUnterminatedReason);
  EXPECT_EQ(fix.kind, FixKind::kOk);
  EXPECT_EQ(fix.reason, std::string(LBLCHECK_REASON_LEN, 'r'));
}

}  // namespace
}  // namespace lblcheck
