// Chooses a reply-time source by name. Kept apart from the interface
// (replies/reply_source.h) so that code which only uses a source does not
// pull in every physics that can make one.
#pragma once

#include <memory>
#include <string>

#include "replies/reply_source.h"

namespace lblcheck {

// `kind_spec`: exact | image | grt | table:FILE | arr:FILE (Bellhop's
// arrivals; the forms of FILE in replies/internal/arrivals_reply_source.h).
// `exact` uses the nominal sound speed the estimator is told
// (scenarios/lbl_config.h), so exact times are exactly consistent with it.
// Throws InputError::option naming `times` (an unknown or unusable source)
// or `trigger` (the level image, grt and arr need: finite, > 0 volts).
std::unique_ptr<ReplySource> make_reply_source(const std::string& kind_spec,
                                               const Scenario& scenario, double trigger_level);

}  // namespace lblcheck
