#!/usr/bin/env bash
# The 1000-point parameter study benchmark of docs/performance.md: Sample Problem 1 over conicity
# 0.02..0.4 (40 points) and secondary lateral stiffness 1e4..3e4 (25 points), speeds 100 to 3000
# in 50 steps, sensitivities on, every core. Prints the wall time, the CPU time (user + system)
# and their ratio (about the number of cores when every core is kept busy).
# Usage: scripts/study-bench.sh [BUILD_DIR]   (default build; the study folder is a temp folder)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/dynalist
dir=$(mktemp -d "${TMPDIR:-/tmp}/dynalist-study-bench.XXXXXX")
trap 'rm -rf "$dir"' EXIT
/usr/bin/time -f '%e %U %S' -o "$dir/time" "$bin" study --quiet --from 100 --to 3000 \
  --vary 'case 2 wheelset * cone=0.02:0.4:40' --vary 'case 2 spring 1 stiffness=1e4:3e4:25' \
  --out "$dir/study" decks/sample1.dat
read -r wall user sys < "$dir/time"
awk -v w="$wall" -v u="$user" -v s="$sys" -v n="$(nproc)" 'BEGIN {
  printf "1000 points: wall %.1f s, CPU %.1f s (user %.1f, system %.1f), CPU/wall %.2f on %d cores\n", w, u + s, u, s, (u + s) / w, n }'
cut -d, -f4 "$dir/study/results.csv" | tail -n +2 | sort | uniq -c
