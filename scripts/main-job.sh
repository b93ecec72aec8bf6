#!/usr/bin/env bash
# Sets up, builds and runs Sample Problem 1: listing in out/sample1.lst, plots in out/sample1.pdf,
# machine-readable results in out/sample1.json, tapes in out/tapes/. Builds only the `dynalist`
# target (Release, in build-main/); scripts/test.sh builds and tests everything.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --main-job
mkdir -p out/tapes
"${DYNALIST_MAIN_BUILD_DIR:-build-main}"/dynalist --tapes out/tapes -o out/sample1.lst --json out/sample1.json --plots out/sample1.pdf decks/sample1.dat
echo "listing: out/sample1.lst  plots: out/sample1.pdf  json: out/sample1.json"
