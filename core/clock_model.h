// Clocks for one-way ranging. In a synchronous LBL system the beacons
// transmit on a schedule kept by their own clocks and the vehicle times each
// arrival by its own: the one-way travel time is what the vehicle's clock
// reads at the arrival minus the scheduled time. Each clock was set at its
// synchronisation (synchronised_at_s, 0 by default) with an offset and runs
// fast or slow by a drift, so that a reading is t + offset + drift (t -
// synchronised_at_s). A clock error of 1 ms is 1.5 m of
// range; a drift of 1 ppm is 86 ms (130 m) a day, which is why one-way
// systems carry ovenised or atomic clocks.
#pragma once

#include <string>

namespace lblcheck {

// Largest offset (s) and drift (ppm) a scenario may give a clock.
inline constexpr double kMaxClockOffsetS = 10.0;
inline constexpr double kMaxClockDriftPpm = 1e4;

struct ClockError {
  double offset_s = 0.0;           // reading minus true time at synchronised_at_s
  double drift_ppm = 0.0;          // rate error, parts per million (positive: runs fast)
  double synchronised_at_s = 0.0;  // true time at which the offset held

  // Reading minus true time at true time t_s.
  double error_at_s(double t_s) const {
    return offset_s + drift_ppm * 1e-6 * (t_s - synchronised_at_s);
  }
  bool perfect() const { return offset_s == 0.0 && drift_ppm == 0.0; }
  // Empty when usable, else what is wrong (field names as in scenario files).
  std::string problem() const;
};

// A signal is scheduled `delay_s` after the ping time t0_s by the beacon's
// clock (its slot; a one-way beacon's "turnaround"): when, after t0_s in
// true time, it leaves. Computed as a difference, so that t0_s of years of
// uptime loses no digits: delay_s exactly when the clock is perfect.
inline double transmit_after_s(const ClockError& beacon_clock, double t0_s, double delay_s) {
  const double rate = beacon_clock.drift_ppm * 1e-6;
  return (delay_s - beacon_clock.error_at_s(t0_s)) / (1.0 + rate);
}

// The one-way time the vehicle measures for that signal, leaving
// `transmit_after_s` after t0_s and travelling `travel_s`: its clock's
// reading at the arrival less the scheduled time t0_s + delay_s. The travel
// time itself when both clocks are perfect.
inline double measured_one_way_s(const ClockError& vehicle_clock, double t0_s, double delay_s,
                                 double transmit_after_s, double travel_s) {
  const double arrival_after_s = transmit_after_s + travel_s;
  return (transmit_after_s - delay_s) + travel_s + vehicle_clock.error_at_s(t0_s) +
         vehicle_clock.drift_ppm * 1e-6 * arrival_after_s;
}

}  // namespace lblcheck
