#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), then configures and builds.
# Usage: scripts/setup.sh [extra cmake -D options]
#   everything (the test command): every target into ${DYNALIST_BUILD_DIR:-build}, RelWithDebInfo
#     with line tables only;
#   scripts/setup.sh --main-job: only the packages and the `dynalist` target the main job runs,
#     a Release build (no debug information) with precompiled headers in
#     ${DYNALIST_MAIN_BUILD_DIR:-build-main}.
# Prints what each step took (packages, configure, compile) on standard error.
set -euo pipefail
cd "$(dirname "$0")/.."

main_job=0
if [ "${1:-}" = --main-job ]; then
  main_job=1
  shift
fi

now() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f s", b - a }'; }

# What the program needs to build and run; the tests and benchmarks need more (GoogleTest, Google
# Benchmark, a one-node Slurm cluster, numpy for the check of the sparse path).
packages=(build-essential cmake pkg-config libeigen3-dev libsuitesparse-dev libcairo2-dev
          nlohmann-json3-dev libopenblas-dev liblapacke-dev libarpack2-dev fonts-dejavu-core)
((main_job)) || packages+=(libgtest-dev libbenchmark-dev slurm-wlm munge python3-numpy)
t=$(now)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "setup: packages $(took "$t")" >&2

if ((main_job)); then
  build_dir=${DYNALIST_MAIN_BUILD_DIR:-build-main}
  # -O2 as in the test build (GCC 12's -O3 adds compile time and false -Wrestrict warnings).
  config=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" -DDYNALIST_PCH=ON
          -DDYNALIST_TESTS=OFF -DDYNALIST_BENCHMARKS=OFF)
  targets=(--target dynalist)
else
  build_dir=${DYNALIST_BUILD_DIR:-build}
  # Line tables only (-g1): enough for sanitizer reports and backtraces, and a third less compile
  # time than full debug information (docs/performance.md, "Build and test time in CI").
  config=(-DCMAKE_BUILD_TYPE=${DYNALIST_BUILD_TYPE:-RelWithDebInfo} "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
  targets=()
fi
t=$(now)
cmake -S . -B "$build_dir" "${config[@]}" "$@" >/dev/null
echo "setup: configure $(took "$t")" >&2
t=$(now)
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
echo "setup: compile $(took "$t")" >&2
