#!/usr/bin/env bash
# Builds the libFuzzer targets in build-fuzz and runs them for 3 x SECONDS in all (default 60: the
# three readers' budget of 60 s each, now shared equally by the four targets, 45 s each).
# Exits non-zero on any finding (crash, sanitizer report, unexpected exception); the
# reproducer is left in build-fuzz/findings/<target>/. The seed is fixed (FUZZ_SEED, default 1) so a
# CI run repeats what was run before submitting; set another seed to explore further.
set -euo pipefail
seconds="${1:-60}"
targets=(deck cdf mdf run)
per_target=$((3 * seconds / ${#targets[@]}))
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$root/build-fuzz"
jobs="${JOBS:-2}"

cmake -S "$root" -B "$build" -DDYNALIST_FUZZ=ON -DDYNALIST_BENCHMARKS=OFF \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
  "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" >/dev/null
cmake --build "$build" --target deck_fuzz cdf_fuzz mdf_fuzz run_fuzz fuzz_seed_tapes -j"$jobs"

# Seed corpora: the sample decks and bad decks; tapes encoded by the seed generator.
corpus="$build/corpus"
rm -rf "$corpus"
mkdir -p "$corpus/deck" "$corpus/cdf" "$corpus/mdf" "$build/tapes"
cp "$root"/decks/*.dat "$corpus/deck/"
find "$root/tests/bad" -name '*.dat' | while read -r f; do
  cp "$f" "$corpus/deck/$(echo "${f#"$root"/tests/bad/}" | tr / _)"
done
cp -r "$corpus/deck" "$corpus/run"  # whole runs start from the same decks
"$build/fuzz_seed_tapes" "$build/tapes"
cp "$build"/tapes/cdf_* "$corpus/cdf/"
cp "$build"/tapes/mdf_* "$corpus/mdf/"

status=0
for target in "${targets[@]}"; do
  findings="$build/findings/$target"
  mkdir -p "$findings" "$corpus/$target.work"
  echo "== ${target}_fuzz for ${per_target}s"
  # -rss_limit_mb: a small input that makes the reader allocate gigabytes is a finding too.
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$build/${target}_fuzz" -max_total_time="$per_target" -seed="${FUZZ_SEED:-1}" -rss_limit_mb=2048 -max_len=8192 \
      -artifact_prefix="$findings/" -print_final_stats=1 \
      "$corpus/$target.work" "$corpus/$target" >"$build/${target}_fuzz.log" 2>&1; then
    echo "FINDING in ${target}_fuzz: see $build/${target}_fuzz.log and $findings/"
    tail -40 "$build/${target}_fuzz.log"
    status=1
  else
    grep -E '^stat::number_of_executed_units|^#[0-9]+ *DONE' "$build/${target}_fuzz.log" || true
  fi
done
exit $status
