#!/usr/bin/env bash
# The suite's one entry point (README, "Two commands"):
#   bash tools/suite.sh bench [bench_all flags...]   install what is missing, build (Release), run bench_all
#   bash tools/suite.sh test                         install what is missing, build (Release), run every test
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
[ $# -gt 0 ] && shift
case "$mode" in bench|test|build) ;; *) echo "usage: bash tools/suite.sh bench|test|build [args]" >&2; exit 2 ;; esac

# Debian 12 packages the build and the tests use (libompl-dev needs the Boost
# libraries at link time without depending on them).
pkgs=(cmake ninja-build g++ pkg-config libompl-dev libboost-serialization-dev libboost-filesystem-dev
      libboost-system-dev libeigen3-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
      libcli11-dev zlib1g-dev python3 python3-matplotlib python3-numpy parallel ompl-demos sqlite3
      pybind11-dev python3-pybind11 python3-dev python3-pytest python3-torch libxsmm-dev)
if command -v dpkg-query >/dev/null && command -v apt-get >/dev/null; then
  missing=()
  for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "suite: installing ${missing[*]}" >&2
    sudo_cmd=(); [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
else
  # No apt: say what the build needs, then try it with whatever is installed.
  echo "suite: apt is not available here, so nothing is installed automatically." >&2
  echo "suite: the build needs a C++20 compiler, CMake >= 3.20, Ninja, OMPL (with Boost serialization," >&2
  echo "suite: filesystem, system), Eigen 3, nlohmann-json, CLI11, GoogleTest + gmock, Google Benchmark;" >&2
  echo "suite: the figures need python3 with matplotlib and numpy. Package names for Fedora and" >&2
  echo "suite: others: docs/running-at-scale.md (\"Builds outside Debian 12\"). Debian names: ${pkgs[*]}" >&2
  for tool in cmake ninja; do
    command -v "$tool" >/dev/null || { echo "suite: $tool is not installed: install it first (see above)" >&2; exit 2; }
  done
fi

build=${UAVVLC_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${UAVVLC_CMAKE_ARGS:-} >/dev/null ||
  { echo "suite: CMake could not configure the build: a dependency is missing (its name is above); see docs/running-at-scale.md" >&2; exit 2; }
cmake --build "$build" -j "$(nproc)"

case "$mode" in
  bench) exec "$build/bench_all" --threads "$(nproc)" --out "$build/bench_quick.json" "$@" ;;
  test) exec ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@" ;;
  build) ;;
esac
