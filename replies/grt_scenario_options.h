// The Gaussian ray tracer's options from a scenario's grt: section. The
// physics (acoustics/grt_options.h) knows no scenario file; this is where the
// scenario's constants become the tracer's own option type.
#pragma once

#include <string>

#include "acoustics/grt_options.h"

namespace lblcheck {

struct GrtParams;

// Validated; throws InputError(where, field, ...) naming the bad field.
GrtOptions grt_options_from(const GrtParams& params, int max_bounces, const std::string& where);

}  // namespace lblcheck
