#!/usr/bin/env bash
# CI fuzzing: builds the libFuzzer targets (fuzz/targets/) with clang under
# ASan+UBSan in a separate build dir, runs each for a short bounded time from
# its seed corpus (fuzz/corpus/<target>/), then replays the corpus as a
# regression run. Fails when a target crashes, leaks or trips a sanitizer;
# a crashing input is saved as build-ci-fuzz/artifacts/<target>/crash-*.
# Bounded: FUZZ_SECONDS per target (default 20 s, FUZZ_JOBS at a time,
# default 2) plus the build; about
# 5 minutes on 2 cores once the libraries are cached by ccache, 2 on the
# libraries of scripts/test.sh --sanitize's clang build
# (LBLCHECK_FUZZ_BUILD_DIR=build-asan).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${LBLCHECK_FUZZ_BUILD_DIR:-$root/build-ci-fuzz}
seconds=${FUZZ_SECONDS:-20}
jobs=${FUZZ_JOBS:-2}
targets=(scenario_yaml reply_table_csv bellhop_arrivals wire_decode ping_log_csv)

if ! command -v clang++ >/dev/null; then
  echo "ci-fuzz: clang++ not found; libFuzzer targets skipped (the corpora are still replayed by ctest)"
  exit 0
fi

# The flags of scripts/test.sh --sanitize under clang, so that a folder that
# stage built (LBLCHECK_FUZZ_BUILD_DIR=build-asan, as .ci/run does) only adds
# the fuzz targets; its tests stay configured. A folder of its own skips them.
own_dir_args=()
if [[ -z ${LBLCHECK_FUZZ_BUILD_DIR:-} ]]; then own_dir_args=(-DLBLCHECK_BUILD_TESTS=OFF); fi
# lld as scripts/test.sh --sanitize links with it, so that this build does not relink that one's.
linker_flags=""
if command -v ld.lld >/dev/null; then linker_flags=-fuse-ld=lld; fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_EXE_LINKER_FLAGS=$linker_flags" "-DCMAKE_SHARED_LINKER_FLAGS=$linker_flags" \
  "-DCMAKE_MODULE_LINKER_FLAGS=$linker_flags" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DLBLCHECK_BUILD_FUZZERS=ON -DLBLCHECK_SANITIZE=ON -DLBLCHECK_BUILD_BENCH=OFF \
  "${own_dir_args[@]}" >/dev/null
cmake --build "$build" -j"$jobs" --target $(printf 'fuzz_%s ' "${targets[@]}")

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# One target: fuzz it, then replay its committed seeds. Prints its lines and
# writes "runs" (or "crash") to $build/result_<target>; a failed replay adds
# "replay-failed".
fuzz_one() {
  local t=$1
  local exe="$build/fuzz/targets/fuzz_$t"
  local seeds="$root/fuzz/corpus/$t"
  local work="$build/corpus/$t"          # grows during the run; the seeds stay as committed
  local art="$build/artifacts/$t"
  local log="$build/fuzz_$t.log" result="$build/result_$t" runs
  mkdir -p "$work" "$art"
  # A fixed seed: the same mutations every run, so CI's verdict is reproducible.
  if "$exe" -seed=1 -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=8192 \
       -artifact_prefix="$art/" -print_final_stats=1 "$work" "$seeds" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "== fuzz $t for ${seconds}s: ok, $runs inputs"
  else
    echo "== fuzz $t for ${seconds}s: FAILED, see $log; inputs in $art/"
    tail -40 "$log"
    runs=crash
  fi
  echo "$runs" >"$result"
  # Regression replay: every committed seed once (no mutation).
  if ! "$exe" -runs=0 -rss_limit_mb=2048 -timeout=10 "$seeds" >"$build/replay_$t.log" 2>&1; then
    echo "   $t: corpus replay FAILED, see $build/replay_$t.log"
    echo replay-failed >>"$result"
  fi
}

# The targets run $jobs at a time: each is bounded by its own wall time, so
# two cores fuzz five targets in three rounds instead of five.
echo "== fuzz ${#targets[@]} targets, ${seconds}s each, $jobs at a time"
running=0
for t in "${targets[@]}"; do
  rm -f "$build/result_$t"
  if ((running >= jobs)); then wait -n || true; running=$((running - 1)); fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait
failed=()
summary=()
for t in "${targets[@]}"; do
  runs=$(head -1 "$build/result_$t" 2>/dev/null || echo crash)
  [[ $runs == crash ]] && failed+=("$t")
  grep -q replay-failed "$build/result_$t" 2>/dev/null && failed+=("$t-replay")
  summary+=("$t=$runs")
done
if ((${#failed[@]})); then
  echo "ci-fuzz: FAILED (${failed[*]}); ${summary[*]}"
  exit 1
fi
echo "ci-fuzz: OK, ${#targets[@]} targets x ${seconds}s, corpora replayed; ${summary[*]}"
