#!/usr/bin/env bash
# Installs clang and libFuzzer if missing, then builds and runs each fuzz target for SECONDS
# (default 60) in build-fuzz (tests/fuzz/fuzz.sh). Non-zero exit on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
command -v clang++ >/dev/null || export PATH="/usr/lib/llvm-14/bin:$PATH"
exec tests/fuzz/fuzz.sh "$@"
