#!/usr/bin/env bash
# The README's second command: set up, build and run the whole test suite.
# Usage: scripts/test.sh [--sanitize]   (--sanitize: ASan + UBSan build in build-asan/)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh" --tests
if [[ "${1:-}" == "--sanitize" ]]; then
  build=$here/build-asan
  # -O1 -g1: fast to compile, still line numbers in sanitizer reports.
  args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DLBLCHECK_SANITIZE=ON
        -DLBLCHECK_BUILD_BENCH=OFF)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
  export LSAN_OPTIONS=suppressions=$here/scripts/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  build=$here/build-test
  args=(-DCMAKE_BUILD_TYPE=Release)
fi
"$here/scripts/build.sh" "$build" "${args[@]}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
