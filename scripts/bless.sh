#!/usr/bin/env bash
# Re-bless the golden listings in tests/regression/golden/ from the current build.
# Run after a reviewed change of the listing; commit the new files with the change.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${DYNALIST_BIN:-build/dynalist}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for d in sample1 sample2 sample3; do
  "$bin" --no-plots --tapes "$tmp/t123" -o "tests/regression/golden/$d.lst" "decks/$d.dat"
done
for d in sample4 sample5; do
  "$bin" --no-plots --tapes "$tmp/$d" -o "tests/regression/golden/$d.lst" "decks/$d.dat"
done
echo "blessed: tests/regression/golden/*.lst"
