// A plugin that breaks the ABI contract in its fix gives an ERROR outcome
// saying how, never a position the harness would believe.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "lblcheck/conformance/battery.h"
#include "transport/abi_convert.h"
#include "transport/internal/inprocess_client.h"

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
  kNanCovariance,
  kAsymmetricCovariance,
  kNonPsdCovariance,
  kUnknownFlag,
  kFlagsOnNoFix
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
    case Misdeed::kAsymmetricCovariance: {
      // A plausible covariance, but xy and yx differ by 1e-6 of the largest entry.
      const double cov[9] = {4, 1, 0, 1 + 4e-6, 3, 0, 0, 0, 2};
      out->has_covariance = 1;
      std::memcpy(out->covariance, cov, sizeof(cov));
      break;
    }
    case Misdeed::kNonPsdCovariance: {
      // Symmetric, positive diagonal, but eigenvalues 3 and -1 in the xy block.
      const double cov[9] = {1, 2, 0, 2, 1, 0, 0, 0, 1};
      out->has_covariance = 1;
      std::memcpy(out->covariance, cov, sizeof(cov));
      break;
    }
    case Misdeed::kUnknownFlag:
      out->flags = LBLCHECK_FLAG_OUTLIER | (1u << 7);
      break;
    case Misdeed::kFlagsOnNoFix:
      out->status = LBLCHECK_NO_FIX;
      out->valid = 0;
      out->flags = 0xffffffffu;
      out->used_beacons = 0xf;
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
      {Misdeed::kAsymmetricCovariance, "not symmetric"},
      {Misdeed::kNonPsdCovariance, "not positive semi-definite"},
      {Misdeed::kUnknownFlag, "unknown flag bits 0x80"},
  };
  for (const auto& [misdeed, words] : cases) {
    const FixOutcome fix = fix_with(misdeed);
    EXPECT_EQ(fix.kind, FixKind::kError) << words;
    EXPECT_FALSE(fix.pos_end_m.has_value()) << words;
    EXPECT_NE(fix.reason.find("contract violation"), std::string::npos) << fix.reason;
    EXPECT_NE(fix.reason.find(words), std::string::npos) << fix.reason;
  }
}

TEST(InProcessContract, FlagsOnAFixThatIsNotOkAreIgnored) {
  const FixOutcome fix = fix_with(Misdeed::kFlagsOnNoFix);
  EXPECT_EQ(fix.kind, FixKind::kNoFix) << fix.reason;
  EXPECT_EQ(fix.flags, 0u);
  EXPECT_EQ(fix.used_beacons, 0u);
}

TEST(InProcessContract, ASymmetricCovarianceWithinRoundingAndAZeroEigenvaluePass) {
  // Asymmetry of 1e-12 of the largest entry (rounding), and a singular but
  // positive semi-definite matrix (a fix with no information along z).
  lblcheck_fix fix{};
  fix.struct_size = sizeof(fix);
  fix.status = LBLCHECK_OK;
  fix.valid = 1;
  fix.has_covariance = 1;
  const double cov[9] = {4, 1, 0, 1 + 4e-12, 3, 0, 0, 0, 0};
  std::memcpy(fix.covariance, cov, sizeof(cov));
  const FixOutcome out = from_abi_fix(fix);
  EXPECT_EQ(out.kind, FixKind::kOk) << out.reason;
}

TEST(InProcessContract, AReasonWithoutItsNulIsReadWithinTheBuffer) {
  const FixOutcome fix = fix_with(Misdeed::kUnterminatedReason);
  EXPECT_EQ(fix.kind, FixKind::kOk);
  EXPECT_EQ(fix.reason, std::string(LBLCHECK_REASON_LEN, 'r'));
}

}  // namespace
}  // namespace lblcheck
