#!/usr/bin/env bash
# Installs the Debian 12 packages lblcheck needs, only those that are missing.
# Usage: scripts/install-deps.sh [--tests]   (--tests adds what only the test suite uses)
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config ccache
  libeigen3-dev libceres-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libfccp-dev libgeographiclib-dev libplplot-dev plplot-driver-cairo libseccomp-dev libspdlog-dev
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev zlib1g-dev
)
if [[ "${1:-}" == "--tests" ]]; then
  # clang + its runtime: the libFuzzer targets and the sanitizer stage; lld: that
  # stage's linker (a third of the GNU linker's time per sanitized test);
  # chromium: the report page check; libpng: pixel-level checks of rendered figures; libxml2: reading junit.xml back; Slurm, munge and GNU
  # parallel: the sharded runs' batch engines (scripts/test-slurm.sh); python3: the
  # layering check (tests/architecture) and the Slurm test's JSON reading; python3-pandas:
  # reading every CSV lblcheck writes as a user would (tests/formats).
  packages+=(clang libclang-rt-14-dev lld chromium libpng-dev python3 python3-pandas libxml2-dev
             slurmctld slurmd slurm-client munge parallel)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "lblcheck: installing missing packages: ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "lblcheck: need root (or sudo) to install: ${missing[*]}" >&2; exit 2; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
