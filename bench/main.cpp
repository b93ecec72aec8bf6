// dynalist_bench: the Google Benchmark suite (bench/*.cpp). Not part of ctest; scripts/bench.sh
// builds it in Release and runs it. DYNALIST_BENCH_LARGE=1 adds the dense 50- and 100-car runs.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
