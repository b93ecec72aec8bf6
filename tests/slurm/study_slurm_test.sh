#!/usr/bin/env bash
# `dynalist study --slurm --wait` on a real one-node Slurm cluster started here
# (scripts/slurm-single-node.sh) gives the same results.csv and results.json bytes as the local
# run of the same study: Sample Problem 1 over conicity (4 points) and secondary lateral
# stiffness (3 points) with the response RMS of u10 and u20 at 450, 3 array tasks of 4 points
# and the dependent assembly job.
# Usage: study_slurm_test.sh DYNALIST_BINARY SOURCE_DIR
# Without root or the packages it fails under CI (CI=true) and is skipped (exit 77) elsewhere.
set -uo pipefail
bin=$1
src=$2

cannot() {
  if [ "${CI:-}" = "true" ]; then
    echo "FAIL: the Slurm cluster cannot start: $* (scripts/setup.sh installs slurm-wlm and munge)" >&2
    exit 1
  fi
  echo "SKIP: the Slurm cluster cannot start: $* (needs root and the Debian packages slurm-wlm, munge)" >&2
  exit 77
}
[ "$(id -u)" -eq 0 ] || cannot "not root"
for p in sbatch slurmctld slurmd munged; do
  command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] || cannot "$p is not installed"
done

work=$(mktemp -d "${TMPDIR:-/tmp}/dynalist-slurm-test.XXXXXX")
cluster="$work/cluster"
cleanup() {
  bash "$src/scripts/slurm-single-node.sh" stop "$cluster" >/dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

if ! bash "$src/scripts/slurm-single-node.sh" start "$cluster"; then
  for f in "$cluster"/*.log; do [ -f "$f" ] && tail -20 "$f" >&2; done
  cannot "scripts/slurm-single-node.sh start failed"
fi
export SLURM_CONF="$cluster/slurm.conf"

grid=(--from 100 --to 3000 --vary 'case 2 wheelset * cone=0.02:0.05:4' --vary 'case 2 spring 1 stiffness=1e4:3e4:3'
      --look 10,20 --at-speed 450)
"$bin" study "${grid[@]}" --quiet --out "$work/local" "$src/decks/sample1.dat" || { echo "FAIL: the local run" >&2; exit 1; }
timeout 90 "$bin" study "${grid[@]}" --slurm --wait --chunk 4 --quiet --out "$work/slurm" "$src/decks/sample1.dat"
status=$?
if [ "$status" -ne 0 ]; then
  echo "FAIL: the Slurm run exited with status $status" >&2
  for f in "$work"/slurm/slurm/*.out "$cluster"/slurmctld.log; do [ -f "$f" ] && { echo "== $f" >&2; tail -20 "$f" >&2; }; done
  exit 1
fi
ls "$work"/slurm/slurm/task-{0,1,2}.out >/dev/null || { echo "FAIL: not three array tasks" >&2; exit 1; }
cmp "$work/local/results.csv" "$work/slurm/results.csv" || { echo "FAIL: results.csv differs" >&2; exit 1; }
cmp "$work/local/results.json" "$work/slurm/results.json" || { echo "FAIL: results.json differs" >&2; exit 1; }
[ "$(wc -l < "$work/slurm/results.csv")" -eq 13 ] || { echo "FAIL: results.csv has not 12 rows" >&2; exit 1; }
head -1 "$work/slurm/results.csv" | grep -q ',damping_ratio,rms_u10,rms_u20$' || { echo "FAIL: results.csv has not the RMS columns" >&2; exit 1; }
echo "PASS: Slurm and local results are the same bytes"
