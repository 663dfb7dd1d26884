// The `grt` reply-time source: each beacon's reply timed on the Gaussian ray
// tracer's arrivals (one traced fan per beacon, shared by every position).
#pragma once

#include <memory>

#include "replies/reply_source.h"

namespace lblcheck {

struct Beacon;

// Throws InputError for bad GRT parameters or profile in the scenario. Over a
// sloping bottom each beacon's arrivals are SlopeGrtModel's.
std::unique_ptr<ReplySource> make_grt_reply_source(const Scenario& scenario, double trigger_level);

// How far a sloping-bottom model's legs may run from `beacon`: a few times
// its distance to the farthest corner of the receiver grid or mission area.
double sloping_reach_m(const Scenario& scenario, const Beacon& beacon);

}  // namespace lblcheck
