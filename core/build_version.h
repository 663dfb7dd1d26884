// The version of this lblcheck build, as results state it: `git describe`
// of the source at build time (e.g. "0.1.0+g2598ede-dirty"), or the CMake
// project version when built from a source tree without git history.
#pragma once

namespace lblcheck {

const char* build_version();

}  // namespace lblcheck
