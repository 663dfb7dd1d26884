// The reply-time sources that need no model beyond the scenario: `exact`
// (straight-line distance over the nominal sound speed) and `image` (the
// image method's eigen-rays, synthesised and timed at a trigger level).
#pragma once

#include <memory>

#include "replies/reply_source.h"

namespace lblcheck {

std::unique_ptr<ReplySource> make_exact_reply_source(const Scenario& scenario);
// The scenario's sound speed must be constant (the image method is isovelocity).
std::unique_ptr<ReplySource> make_image_reply_source(const Scenario& scenario,
                                                     double trigger_level);

}  // namespace lblcheck
