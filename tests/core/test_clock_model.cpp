// One-way timing with clocks that are off: each reading against the closed
// form of a clock that reads t + offset + drift (t - t_sync).
#include <gtest/gtest.h>

#include <cmath>

#include "core/clock_model.h"

namespace lblcheck {
namespace {

constexpr double kTravelS = 0.0456;  // 70 m at 1535 m/s

TEST(ClockModel, PerfectClocksMeasureTheTravelTimeBitForBit) {
  const ClockError perfect;
  for (const double t0_s : {0.0, 12.5, 3.2e9}) {
    for (const double delay_s : {0.0, 0.1, 0.025}) {
      const double sent_after_s = transmit_after_s(perfect, t0_s, delay_s);
      EXPECT_EQ(sent_after_s, delay_s);
      EXPECT_EQ(measured_one_way_s(perfect, t0_s, delay_s, sent_after_s, kTravelS), kTravelS);
    }
  }
}

TEST(ClockModel, AVehicleClockAheadReadsEveryArrivalLate) {
  const ClockError ahead{1e-3, 0.0, 0.0};
  EXPECT_NEAR(measured_one_way_s(ahead, 100.0, 0.0, 0.0, kTravelS), kTravelS + 1e-3, 1e-15);
}

TEST(ClockModel, ABeaconClockAheadTransmitsEarly) {
  // It reads t0 + delay 1 ms before true t0 + delay: the signal is out
  // 1 ms early, and the vehicle's perfect clock measures 1 ms less.
  const ClockError beacon{1e-3, 0.0, 0.0};
  const double sent_after_s = transmit_after_s(beacon, 100.0, 0.1);
  EXPECT_NEAR(sent_after_s, 0.1 - 1e-3, 1e-15);
  EXPECT_NEAR(measured_one_way_s(ClockError{}, 100.0, 0.1, sent_after_s, kTravelS), kTravelS - 1e-3,
              1e-15);
}

TEST(ClockModel, DriftAccumulatesFromTheSynchronisation) {
  // 0.5 ppm for 1000 s since the clocks were set: 0.5 ms fast at t0; over
  // the travel time itself a further 0.5e-6 x 0.0456 s.
  const ClockError fast{0.0, 0.5, 3600.0};
  const double t0_s = 4600.0;
  EXPECT_NEAR(fast.error_at_s(t0_s), 5e-4, 1e-15);
  EXPECT_NEAR(measured_one_way_s(fast, t0_s, 0.0, 0.0, kTravelS),
              kTravelS + 5e-4 + 0.5e-6 * kTravelS, 1e-15);
  // The same drift on the beacon: true time of transmission t_tx solves
  // t_tx + 0.5e-6 (t_tx - 3600) = t0 + delay.
  const double delay_s = 0.2;
  const double t_tx = (t0_s + delay_s + 0.5e-6 * 3600.0) / (1.0 + 0.5e-6);
  EXPECT_NEAR(transmit_after_s(fast, t0_s, delay_s), t_tx - t0_s, 1e-12);
}

TEST(ClockModel, ProblemsNameTheField) {
  EXPECT_EQ(ClockError{}.problem(), "");
  EXPECT_NE((ClockError{11.0, 0.0, 0.0}).problem().find("offset_s"), std::string::npos);
  EXPECT_NE((ClockError{0.0, 2e4, 0.0}).problem().find("drift_ppm"), std::string::npos);
  EXPECT_NE((ClockError{0.0, 0.0, std::nan("")}).problem().find("synchronised_at_s"),
            std::string::npos);
}

}  // namespace
}  // namespace lblcheck
