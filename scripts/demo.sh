#!/usr/bin/env bash
# The README's first command: set up, build (Release) and run the main job on
# the built-in paper scenario with the built-in paper-like estimator.
# Usage: scripts/demo.sh [OUTPUT_DIR]   (default: out/demo)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/out/demo}
"$here/scripts/install-deps.sh"
# Neither tests nor benchmarks: the demo needs the lblcheck executable only.
"$here/scripts/build.sh" "$here/build" -DCMAKE_BUILD_TYPE=Release -DLBLCHECK_BUILD_TESTS=OFF \
  -DLBLCHECK_BUILD_BENCH=OFF
set +e
"$here/build/cli/lblcheck" demo -o "$out"
rc=$?
set -e
echo "lblcheck: report in $out/index.html (exit code $rc: 1 means estimator defects were found)"
# The paper-like estimator has a planted defect: finding it (exit 1) is the demo working.
[[ $rc -le 1 ]]
