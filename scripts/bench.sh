#!/usr/bin/env bash
# The benchmark suite of docs/performance.md, in one run:
#   1. builds Release with DYNALIST_BENCHMARKS=ON in build-bench (dynalist, dynalist_bench);
#   2. runs dynalist_bench -> out/bench.json (DYNALIST_BENCH_LARGE=1 adds the dense 50/100 cars);
#   3. runs scripts/numpy_eig.py (numpy.linalg.eig on the eigen benchmark's matrices) when it exists;
#   4. Sample Problem 1 end to end against `dynalist --version` (process start-up), with hyperfine
#      when installed: listing and JSON without plots, and the main job's run with its PDF;
#   5. whole-deck time and peak RSS (/usr/bin/time -v) of train decks N = 1, 10, 50, 100 by the
#      sparse path (`--system-method sparse`; the dense path when the option does not exist yet,
#      and then N = 50, 100 only with DYNALIST_BENCH_LARGE=1).
# Writes out/bench.json, out/numpy.txt, out/wholedeck.tsv, out/startup.md and out/summary.txt.
# Usage: scripts/bench.sh [--no-build] [--filter REGEX]   (REGEX for --benchmark_filter)
set -euo pipefail
cd "$(dirname "$0")/.."

build=${DYNALIST_BENCH_BUILD_DIR:-build-bench}
out=${DYNALIST_BENCH_OUT:-out}
filter=""
do_build=1
while (($#)); do
  case "$1" in
    --no-build) do_build=0 ;;
    --filter) filter="$2"; shift ;;
    *) echo "bench.sh: unknown option $1" >&2; exit 1 ;;
  esac
  shift
done
mkdir -p "$out/decks" "$out/tapes"

# Tools: hyperfine (timings) and GNU time (peak RSS), from Debian when missing.
need=()
command -v hyperfine >/dev/null || need+=(hyperfine)
[ -x /usr/bin/time ] || need+=(time)
if ((${#need[@]})) && command -v apt-get >/dev/null; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "bench: installing ${need[*]}"
  ($sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${need[@]}") \
    >/dev/null 2>&1 || echo "bench: could not install ${need[*]}; falling back" >&2
fi

if ((do_build)); then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDYNALIST_BENCHMARKS=ON >/dev/null
  cmake --build "$build" --target dynalist dynalist_bench -j"$(nproc)"
fi
bin="$build/dynalist"
summary="$out/summary.txt"
{
  echo "dynalist benchmark run $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(nproc) cores"
  grep -m1 'model name' /proc/cpuinfo || true
  echo "OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset} OPENBLAS_L2_SIZE=${OPENBLAS_L2_SIZE:-unset} OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-unset}"
} >"$summary"

# 2. Google Benchmark suite (its context names the OpenBLAS kernel that ran).
bench_args=(--benchmark_out="$out/bench.json" --benchmark_out_format=json)
[ -n "$filter" ] && bench_args+=(--benchmark_filter="$filter")
"$build/dynalist_bench" "${bench_args[@]}" | tee "$out/bench.txt"

# 3. numpy on the same matrices (written by the eigen benchmarks).
if [ -f scripts/numpy_eig.py ]; then
  sizes=(16 50 100 200 400)
  [ "${DYNALIST_BENCH_LARGE:-0}" = 1 ] && sizes+=(800 1600)
  py=/usr/bin/python3  # Debian's python3-numpy (the script's own shebang)
  [ -x "$py" ] || py=python3
  "$py" scripts/numpy_eig.py "${sizes[@]}" | tee "$out/numpy.txt" || echo "bench: numpy_eig.py failed" >&2
fi

# Median wall time in seconds of a command (hyperfine, or a loop with date +%s%N).
median_seconds() {
  local runs=$1 name=$2; shift 2
  if command -v hyperfine >/dev/null; then
    hyperfine -N --warmup 1 --runs "$runs" --export-json "$out/hyperfine_$name.json" "$*" >/dev/null 2>&1 ||
      hyperfine --warmup 1 --runs "$runs" --export-json "$out/hyperfine_$name.json" "$*" >/dev/null
    python3 -c "import json,sys; print('%.4f' % json.load(open(sys.argv[1]))['results'][0]['median'])" "$out/hyperfine_$name.json"
  else
    local t=() i s e
    "$@" >/dev/null 2>&1 || true
    for ((i = 0; i < runs; i++)); do
      s=$(date +%s%N); "$@" >/dev/null 2>&1 || true; e=$(date +%s%N)
      t+=($(((e - s) / 1000)))
    done
    printf '%s\n' "${t[@]}" | sort -n | awk '{a[NR]=$1} END {printf "%.4f\n", a[int((NR+1)/2)]/1e6}'
  fi
}

# 4. Sample Problem 1 end to end vs process start-up.
sp1_cmd=("$bin" --no-plots --tapes "$out/tapes" -o "$out/sp1.lst" --json "$out/sp1.json" decks/sample1.dat)
t_version=$(median_seconds 30 version "$bin" --version)
t_sp1=$(median_seconds 30 sp1 "${sp1_cmd[@]}")
ratio=$(python3 -c "print('%.2f' % ($t_sp1 / $t_version))")
pdf_cmd=("$bin" --tapes "$out/tapes" -o "$out/sp1.lst" --json "$out/sp1.json" --plots "$out/sp1.pdf" decks/sample1.dat)
t_pdf=$(median_seconds 30 sp1_pdf "${pdf_cmd[@]}")
pdf_ratio=$(python3 -c "print('%.2f' % ($t_pdf / $t_version))")
{
  echo "| run | median (ms) |"
  echo "|---|---|"
  echo "| dynalist --version | $(python3 -c "print('%.2f' % ($t_version*1e3))") |"
  echo "| Sample Problem 1, listing + JSON, no plots | $(python3 -c "print('%.2f' % ($t_sp1*1e3))") |"
  echo "| ratio (goal: within 3x) | $ratio |"
  echo "| Sample Problem 1, listing + JSON + PDF (the main job) | $(python3 -c "print('%.2f' % ($t_pdf*1e3))") |"
  echo "| ratio (goal: within 2.5x) | $pdf_ratio |"
} >"$out/startup.md"
cat "$out/startup.md" | tee -a "$summary"

# 5. Whole train decks: time and peak RSS.
method=()
if "$bin" --help | grep -q -- '--system-method'; then
  method=(--system-method sparse)
  path=sparse
else
  path=dense
  echo "bench: dynalist has no --system-method yet: whole decks by the dense path" | tee -a "$summary"
fi
printf 'cars\tpath\tmedian_s\tpeak_rss_kib\n' >"$out/wholedeck.tsv"
for cars in 1 10 50 100; do
  if [ "$path" = dense ] && ((cars >= 50)) && [ "${DYNALIST_BENCH_LARGE:-0}" != 1 ]; then continue; fi
  deck="$out/decks/train$cars.dat"
  "$bin" train-deck --cars "$cars" -o "$deck"
  mkdir -p "$out/tapes/train$cars"
  cmd=("$bin" --no-plots "${method[@]}" --tapes "$out/tapes/train$cars" -o "$out/train$cars.lst"
       --json "$out/train$cars.json" "$deck")
  runs=5
  ((cars >= 50)) && runs=3
  t=$(median_seconds "$runs" "train$cars" "${cmd[@]}")
  rss=$(/usr/bin/time -v "${cmd[@]}" 2>&1 >/dev/null | awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}')
  printf '%s\t%s\t%s\t%s\n' "$cars" "$path" "$t" "$rss" >>"$out/wholedeck.tsv"
done
column -t "$out/wholedeck.tsv" | tee -a "$summary"
echo "bench: results in $out/ (bench.json, wholedeck.tsv, startup.md, summary.txt)"
