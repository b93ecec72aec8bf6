#!/usr/bin/env bash
# The sparse path's least-damped modes of 3-car trains (soft and stiff couplers) against numpy's
# dense eigenvalues of the same reduced system, read back from the run's TAPE12 by
# scripts/numpy_least_damped.py (its own reader of docs/file-formats.md's layout), and the check
# itself refusing a run whose eigenvalue is moved by 1e-6 relative.
# Usage: least_damped_numpy_test.sh DYNALIST_BINARY SOURCE_DIR
# Without numpy it fails under CI (CI=true) and is skipped (exit 77) elsewhere.
set -euo pipefail
bin=$1
src=$2
python=/usr/bin/python3
if ! "$python" -c "import numpy" 2>/dev/null; then
  [ "${CI:-}" = "true" ] && { echo "FAIL: numpy is missing (scripts/setup.sh installs python3-numpy)" >&2; exit 1; }
  echo "SKIP: needs /usr/bin/python3 with numpy (Debian python3-numpy)" >&2
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/dynalist-numpy-test.XXXXXX")
trap 'rm -rf "$work"' EXIT

for k in 1e4 1e6; do
  d="$work/$k"
  mkdir -p "$d"
  "$bin" train-deck --cars 3 --coupler-stiffness "$k" -o "$d/train.dat"
  "$bin" --no-plots --quiet --system-method sparse --least-damped 10 --tapes "$d/tapes" \
    -o "$d/train.lst" --json "$d/train.json" "$d/train.dat"
  "$python" "$src/scripts/numpy_least_damped.py" "$d/tapes/TAPE12" "$d/train.json"
done

# The same check must refuse a wrong eigenvalue: the first mode moved by 1e-6 of its magnitude.
"$python" - "$work/1e6/train.json" "$work/moved.json" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
case = next(c for c in run["cases"] if c.get("ntype") == 3)
ev = case["least_damped"][0]["eigenvalue"]
ev[0] += 1e-6 * abs(complex(*ev))
json.dump(run, open(sys.argv[2], "w"))
PY
if "$python" "$src/scripts/numpy_least_damped.py" "$work/1e6/tapes/TAPE12" "$work/moved.json" >/dev/null; then
  echo "FAIL: a least-damped eigenvalue moved by 1e-6 passed the check" >&2
  exit 1
fi
echo "PASS"
