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
  # clang by default (GCC with LBLCHECK_SANITIZE_CXX=g++): it compiles this
  # stage in about two thirds of GCC's time, and with the flags
  # scripts/ci-fuzz.sh builds its libraries with, so .ci/run builds the
  # fuzz targets in this folder on the libraries already here. GCC where
  # clang is missing.
  default_cxx=$(command -v clang++ >/dev/null && echo clang++ || echo g++)
  sanitize_cxx=${LBLCHECK_SANITIZE_CXX:-$default_cxx}
  sanitize_cc=$([[ $sanitize_cxx == clang++ ]] && echo clang || echo gcc)
  args+=(-DCMAKE_C_COMPILER="$sanitize_cc" -DCMAKE_CXX_COMPILER="$sanitize_cxx")
  # lld links a sanitized test in about a third of the GNU linker's time
  # (0.34 s against 0.95 s; this stage links some 150 executables and plugins).
  linker_flags=""
  if [[ $sanitize_cxx == clang++ ]] && command -v ld.lld >/dev/null; then linker_flags=-fuse-ld=lld; fi
  args+=("-DCMAKE_EXE_LINKER_FLAGS=$linker_flags" "-DCMAKE_SHARED_LINKER_FLAGS=$linker_flags"
         "-DCMAKE_MODULE_LINKER_FLAGS=$linker_flags")
  # A build folder configured with the other compiler cannot switch in place.
  if [[ -f $build/CMakeCache.txt ]]; then
    cached=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
    if [[ $(realpath -q "$cached") != $(realpath -q "$(command -v "$sanitize_cxx")") ]]; then
      rm -rf "$build/CMakeCache.txt" "$build/CMakeFiles"
    fi
  fi
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
  export LSAN_OPTIONS=suppressions=$here/scripts/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # Not the tests whose work is another program's: installing the kit and
  # building projects against it (packaging) and rendering the report pages
  # in Chromium (browser). The Release run above them has them all.
  ctest_args=(-LE 'packaging|browser')
else
  build=$here/build-test
  args=(-DCMAKE_BUILD_TYPE=Release)
  ctest_args=()
fi
"$here/scripts/build.sh" "$build" "${args[@]}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600 "${ctest_args[@]}"
