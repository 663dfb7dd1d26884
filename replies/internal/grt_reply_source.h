// The `grt` reply-time source: each beacon's reply timed on the Gaussian ray
// tracer's arrivals (one traced fan per beacon, shared by every position).
#pragma once

#include <memory>

#include "replies/reply_source.h"

namespace lblcheck {

// Throws InputError for bad GRT parameters or profile in the scenario.
std::unique_ptr<ReplySource> make_grt_reply_source(const Scenario& scenario, double trigger_level);

}  // namespace lblcheck
