// careful_lm, the second control estimator (tests/estimators/careful/): its
// fixes, flags, used beacons and covariance, through its ABI table itself
// (dlopen), because the in-process client does not forward the appended fix
// fields on every branch; and the whole conformance battery.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "lblcheck/estimator_abi.h"
#include "lblcheck_test_plugins.h"
#include "lblcheck/conformance/gtest.h"

namespace lblcheck {
namespace {

constexpr double kSoundSpeedMps = 1535.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Vec = Eigen::Vector3d;

const lblcheck_estimator_api& api() {
  static const lblcheck_estimator_api* table = [] {
    void* handle = dlopen(test_plugins::kCarefulLm, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) return static_cast<const lblcheck_estimator_api*>(nullptr);
    auto entry = reinterpret_cast<lblcheck_entry_fn>(dlsym(handle, LBLCHECK_ENTRY_SYMBOL));
    return entry != nullptr ? entry(LBLCHECK_ABI_VERSION) : nullptr;
  }();
  if (table == nullptr) throw std::runtime_error("cannot load careful_lm");
  return *table;
}

std::vector<Vec> paper_square(const Vec& offset_m = Vec::Zero()) {
  return {Vec(0, 0, 10) + offset_m, Vec(100, 0, 10) + offset_m, Vec(100, 100, 10) + offset_m,
          Vec(0, 100, 10) + offset_m};
}

// An estimator instance for one layout, with its options.
class Instance {
 public:
  explicit Instance(const std::vector<Vec>& beacons_m, double timing_sigma_s = 0.0,
                    std::vector<std::pair<std::string, std::string>> options = {}) {
    std::memset(&config_, 0, sizeof(config_));
    config_.struct_size = sizeof(config_);
    config_.num_beacons = static_cast<uint32_t>(beacons_m.size());
    for (size_t i = 0; i < beacons_m.size(); ++i)
      config_.beacons[i] = {beacons_m[i].x(), beacons_m[i].y(), beacons_m[i].z()};
    config_.sound_speed_mps = kSoundSpeedMps;
    config_.turnaround_s = 0.0;
    config_.timing_sigma_s = timing_sigma_s;
    config_.num_options = static_cast<uint32_t>(options.size());
    for (size_t o = 0; o < options.size(); ++o) {
      std::strncpy(config_.options[o].key, options[o].first.c_str(), LBLCHECK_OPTION_LEN - 1);
      std::strncpy(config_.options[o].value, options[o].second.c_str(), LBLCHECK_OPTION_LEN - 1);
    }
    char error[256] = {0};
    self_ = api().create(&config_, error, sizeof(error));
    error_ = error;
  }
  ~Instance() {
    if (self_ != nullptr) api().destroy(self_);
  }
  bool created() const { return self_ != nullptr; }
  const std::string& error() const { return error_; }
  const lblcheck_config& config() const { return config_; }

  // A ping with the exact reply times from truth_m.
  lblcheck_ping exact_ping(const Vec& truth_m) const {
    lblcheck_ping ping;
    std::memset(&ping, 0, sizeof(ping));
    ping.struct_size = sizeof(ping);
    ping.num_beacons = config_.num_beacons;
    for (uint32_t i = 0; i < LBLCHECK_MAX_BEACONS; ++i) ping.twtt_s[i] = kNaN;
    for (uint32_t i = 0; i < config_.num_beacons; ++i) {
      const lblcheck_beacon& b = config_.beacons[i];
      ping.twtt_s[i] = 2.0 * (truth_m - Vec(b.x_m, b.y_m, b.z_m)).norm() / kSoundSpeedMps;
    }
    ping.has_depth = 1;
    ping.depth_m = truth_m.z();
    return ping;
  }
  lblcheck_fix fix(const lblcheck_ping& ping) const {
    lblcheck_fix out;
    std::memset(&out, 0, sizeof(out));
    out.struct_size = sizeof(out);
    const int32_t status = api().fix(self_, &ping, &out);
    EXPECT_EQ(status, out.status);
    return out;
  }

 private:
  lblcheck_config config_;
  lblcheck_estimator* self_ = nullptr;
  std::string error_;
};

Vec position(const lblcheck_fix& f) {
  return Vec(f.x_m, f.y_m, f.z_m);
}

TEST(CarefulLm, DeclaresItsCapabilities) {
  const uint32_t expected = LBLCHECK_CAP_STATELESS | LBLCHECK_CAP_USES_PRIOR |
                            LBLCHECK_CAP_COVARIANCE | LBLCHECK_CAP_NO_DEPTH | LBLCHECK_CAP_FLAGS;
  EXPECT_EQ(api().capabilities, expected);
  EXPECT_EQ(api().max_beacons, 16u);
  EXPECT_EQ(api().struct_size, sizeof(lblcheck_estimator_api));
}

TEST(CarefulLm, ExactOnThePaperSquare) {
  const Instance estimator(paper_square());
  ASSERT_TRUE(estimator.created()) << estimator.error();
  for (const Vec& truth : {Vec(50, 50, 20), Vec(0.3, 0.4, 20), Vec(50, 0, 20), Vec(100, 37, 5),
                           Vec(150, -60, 20), Vec(-300, 450, 40)}) {
    const lblcheck_fix f = estimator.fix(estimator.exact_ping(truth));
    ASSERT_EQ(f.status, LBLCHECK_OK) << truth.transpose() << ": " << f.reason;
    EXPECT_LT((position(f) - truth).norm(), 1e-3) << truth.transpose();
    EXPECT_EQ(f.flags, 0u) << truth.transpose() << ": " << f.reason;
    EXPECT_EQ(f.used_beacons, 0xFu);
    EXPECT_EQ(f.has_covariance, 1);
  }
}

TEST(CarefulLm, ExactOnAnOffsetLayout) {
  for (const Vec& offset : {Vec(5000, -5000, 0), Vec(4.5e6, 6.1e6, 0), Vec(1e7, 1e7, 0)}) {
    const Instance estimator(paper_square(offset));
    for (const Vec& local : {Vec(50, 50, 20), Vec(0.3, 0.4, 20), Vec(170, 20, 30)}) {
      const Vec truth = local + offset;
      const lblcheck_fix f = estimator.fix(estimator.exact_ping(truth));
      ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
      EXPECT_LT((position(f) - truth).norm(), 1e-3)
          << offset.transpose() << " + " << local.transpose();
    }
  }
}

TEST(CarefulLm, LateReplyIsRejectedAsAnOutlier) {
  std::vector<Vec> beacons = paper_square();
  beacons.push_back(Vec(50, -40, 12));
  const Instance estimator(beacons);
  const Vec truth(40, 60, 25);
  lblcheck_ping ping = estimator.exact_ping(truth);
  ping.twtt_s[2] += 0.010;  // multipath: 7.7 m long
  const lblcheck_fix f = estimator.fix(ping);
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  EXPECT_TRUE(f.flags & LBLCHECK_FLAG_OUTLIER);
  EXPECT_EQ(f.used_beacons, 0x1Fu & ~(1u << 2));
  EXPECT_LT((position(f) - truth).norm(), 0.01);
}

TEST(CarefulLm, LateReplyWithoutRedundancyIsDeclined) {
  const Instance estimator(paper_square());
  lblcheck_ping ping = estimator.exact_ping(Vec(40, 60, 25));
  ping.twtt_s[2] += 0.010;
  ping.twtt_s[3] = kNaN;  // 3 replies at known depth: 1 spare, no subset can show which is wrong
  EXPECT_EQ(estimator.fix(ping).status, LBLCHECK_NO_FIX);
}

TEST(CarefulLm, CoplanarWithoutDepthTakesTheShallowerRootFlagged) {
  const Instance estimator(paper_square());
  const Vec truth(30, 70, 4);  // mirror root at z = 16
  lblcheck_ping ping = estimator.exact_ping(truth);
  ping.has_depth = 0;
  const lblcheck_fix f = estimator.fix(ping);
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  EXPECT_TRUE(f.flags & LBLCHECK_FLAG_AMBIGUOUS);
  EXPECT_LT((position(f) - truth).norm(), 1e-3);
  // Both roots fit exactly: the covariance owns the even chance of the other
  // root 12 m deeper (variance at least 0.5 x 12^2 in z).
  ASSERT_EQ(f.has_covariance, 1);
  EXPECT_GE(f.covariance[8], 0.5 * 144.0 * 0.999);
}

TEST(CarefulLm, CoplanarWithoutDepthFollowsThePriorToTheDeeperRoot) {
  const Instance estimator(paper_square());
  const Vec truth(30, 70, 4);
  const Vec mirror(30, 70, 16);
  lblcheck_ping ping = estimator.exact_ping(truth);
  ping.has_depth = 0;
  ping.has_prior = 1;
  ping.prior_x_m = 31;
  ping.prior_y_m = 69;
  ping.prior_z_m = 15;
  const lblcheck_fix f = estimator.fix(ping);
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  EXPECT_TRUE(f.flags & LBLCHECK_FLAG_AMBIGUOUS);
  EXPECT_LT((position(f) - mirror).norm(), 1e-3);
}

TEST(CarefulLm, RootAboveTheSurfaceIsNoAmbiguity) {
  const Instance estimator(paper_square());
  const Vec truth(30, 70, 35);  // mirror root at z = -15: impossible
  lblcheck_ping ping = estimator.exact_ping(truth);
  ping.has_depth = 0;
  const lblcheck_fix f = estimator.fix(ping);
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  EXPECT_EQ(f.flags & LBLCHECK_FLAG_AMBIGUOUS, 0u);
  EXPECT_LT((position(f) - truth).norm(), 1e-3);
}

TEST(CarefulLm, NonCoplanarWithoutDepthIsUnique) {
  std::vector<Vec> beacons = paper_square();
  beacons[2].z() = 60;
  const Instance estimator(beacons);
  const Vec truth(30, 70, 20);
  lblcheck_ping ping = estimator.exact_ping(truth);
  ping.has_depth = 0;
  const lblcheck_fix f = estimator.fix(ping);
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  EXPECT_EQ(f.flags, 0u) << f.reason;
  EXPECT_LT((position(f) - truth).norm(), 1e-3);
}

TEST(CarefulLm, CollinearWithDepthIsFlagged) {
  const Instance estimator({Vec(0, 0, 10), Vec(40, 0, 10), Vec(100, 0, 10)});
  const Vec truth(30, 25, 20);
  const Vec mirror(30, -25, 20);
  const lblcheck_fix f = estimator.fix(estimator.exact_ping(truth));
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  EXPECT_TRUE(f.flags & LBLCHECK_FLAG_AMBIGUOUS);
  EXPECT_LT(std::min((position(f) - truth).norm(), (position(f) - mirror).norm()), 1e-3);
}

TEST(CarefulLm, TwoRepliesGiveNoFix) {
  const Instance estimator(paper_square());
  lblcheck_ping ping = estimator.exact_ping(Vec(50, 50, 20));
  ping.twtt_s[0] = ping.twtt_s[1] = kNaN;
  const lblcheck_fix f = estimator.fix(ping);
  EXPECT_EQ(f.status, LBLCHECK_NO_FIX);
  EXPECT_EQ(f.valid, 0);
}

TEST(CarefulLm, BadInputIsRefused) {
  const Instance estimator(paper_square());
  const lblcheck_ping good = estimator.exact_ping(Vec(50, 50, 20));
  lblcheck_ping ping = good;
  ping.depth_m = kNaN;
  EXPECT_EQ(estimator.fix(ping).status, LBLCHECK_INVALID_INPUT);
  ping = good;
  ping.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(estimator.fix(ping).status, LBLCHECK_INVALID_INPUT);
  for (double bad : {-0.05, 0.0, std::numeric_limits<double>::infinity(), 1e300}) {
    ping = good;
    ping.twtt_s[1] = bad;
    EXPECT_EQ(estimator.fix(ping).status, LBLCHECK_INVALID_INPUT) << bad;
  }
}

TEST(CarefulLm, CreateRefusesCoincidentBeaconsAndUnknownKeys) {
  std::vector<Vec> beacons = paper_square();
  beacons[1] = beacons[0];
  const Instance coincident(beacons);
  EXPECT_FALSE(coincident.created());
  const Instance misspelt(paper_square(), 0.0, {{"range_sigma", "0.1"}});
  EXPECT_FALSE(misspelt.created());
  EXPECT_NE(misspelt.error().find("range_sigma"), std::string::npos) << misspelt.error();
  const Instance good(paper_square(), 0.0, {{"range_sigma_m", "0.1"}});
  EXPECT_TRUE(good.created()) << good.error();
}

// sigma^2 (J^T J)^-1 at the fix, with sigma the stated timing noise x c.
Eigen::Matrix3d expected_covariance(const std::vector<Vec>& beacons, const Vec& fix_m,
                                    double sigma_m, bool known_depth) {
  const int k = known_depth ? 2 : 3;
  Eigen::MatrixXd j(static_cast<int>(beacons.size()), k);
  for (size_t i = 0; i < beacons.size(); ++i) {
    const Vec u = (fix_m - beacons[i]).normalized();
    for (int c = 0; c < k; ++c) j(static_cast<int>(i), c) = u(c);
  }
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  out.topLeftCorner(k, k) = sigma_m * sigma_m * (j.transpose() * j).inverse();
  return out;
}

TEST(CarefulLm, CovarianceIsSigmaSquaredTimesInverseNormalMatrix) {
  const double timing_sigma_s = 2e-5;
  const double sigma_m = timing_sigma_s * kSoundSpeedMps;
  std::vector<Vec> beacons = paper_square();
  beacons[2].z() = 60;  // off one plane, for the 3-D case too
  const Instance estimator(beacons, timing_sigma_s);
  for (bool known_depth : {true, false}) {
    const Vec truth(20, 65, 30);
    lblcheck_ping ping = estimator.exact_ping(truth);
    ping.has_depth = known_depth ? 1 : 0;
    const lblcheck_fix f = estimator.fix(ping);
    ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
    ASSERT_EQ(f.has_covariance, 1);
    const Eigen::Matrix3d cov =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.covariance);
    EXPECT_LT((cov - cov.transpose()).norm(), 1e-15);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    EXPECT_GE(eig.eigenvalues().minCoeff(), 0.0);
    const Eigen::Matrix3d expected =
        expected_covariance(beacons, position(f), sigma_m, known_depth);
    EXPECT_LT((cov - expected).norm(), 1e-9 * expected.norm()) << cov << "\n" << expected;
  }
}

// A thin layout (8 beacons within 1 m of a line), the vehicle on that line
// and noisy replies (a ping lblcheck fuzz found): the noise pushed the fix
// 0.8 m off the line, where J^T J looks 4 x stronger across it than at the
// truth. The covariance must not claim more than the Cramer-Rao bound at the
// truth allows (0.357 m^2 across the line) by over the fuzz's factor 4.
TEST(CarefulLm, WeakGeometryCovarianceStaysNearTheBound) {
  const std::vector<Vec> beacons = {Vec(0, 0.5754841204765269, 10),
                                    Vec(14.285714285714286, -0.17796284807773688, 10),
                                    Vec(28.571428571428573, -0.0121420954936109, 10),
                                    Vec(42.857142857142854, 0.9636852735024308, 10),
                                    Vec(57.142857142857146, 0.3716324776642643, 10),
                                    Vec(71.42857142857143, -0.9187500088204115, 10),
                                    Vec(85.71428571428571, -0.08968774007076297, 10),
                                    Vec(100, 0.4171196323447315, 10)};
  const Instance estimator(beacons, 5.462219972278625e-05);
  lblcheck_ping ping = estimator.exact_ping(Vec(50, 0.02246763234100968, 10));
  const double twtt_s[] = {0.06507810196752192, 0.04659212444695982,  0.027879275870733668,
                           0.00960621950511064, 0.009435779954015101, 0.027872941423747917,
                           0.04641808000315205, 0.06519731934101164};
  for (int i = 0; i < 8; ++i) ping.twtt_s[i] = twtt_s[i];
  const lblcheck_fix f = estimator.fix(ping);
  ASSERT_EQ(f.status, LBLCHECK_OK) << f.reason;
  ASSERT_EQ(f.has_covariance, 1);
  EXPECT_GE(f.covariance[4], 0.357 / 4.0);
}

TEST(CarefulLm, SamePingSameFixWhateverCameBefore) {
  const Instance estimator(paper_square());
  const lblcheck_ping a = estimator.exact_ping(Vec(12, 80, 20));
  lblcheck_ping b = estimator.exact_ping(Vec(90, 3, 40));
  b.t_s = 1e9;
  const lblcheck_fix first = estimator.fix(a);
  estimator.fix(b);
  const lblcheck_fix again = estimator.fix(a);
  EXPECT_EQ(std::memcmp(&first, &again, sizeof(first)), 0);
}

LBLCHECK_CONFORMANCE_SUITE(CarefulLm, lblcheck::test_plugins::kCarefulLm);

}  // namespace
}  // namespace lblcheck
