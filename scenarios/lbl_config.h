// What an estimator is told about a scenario (core/ping.h types), so every
// command builds its LblConfig and Pings the same way.
#pragma once

#include "core/ping.h"
#include "scenarios/scenario.h"

namespace lblcheck {

// The speed an estimator is configured with: the constant speed, or for a
// profile the harmonic mean over the water column (depth / one-way vertical
// travel time), which is what a single-speed estimator would be set to.
double nominal_sound_speed_mps(const Waveguide& water);

// Beacons, nominal sound speed and turnaround of `scenario`.
LblConfig make_lbl_config(const Scenario& scenario);

// The estimator's view of a recorded ping (the truth and the note stay behind).
Ping to_ping(const PingRecord& record);

}  // namespace lblcheck
