// The pipeline stage by stage, in-process through the library (tapes in a temp folder, the
// listing into a discarding stream): deck parsing, COMGEN, Segment 1, Segment 3 (synthesis +
// system eigen), Segment 4 (response) and the whole deck, for Sample Problem 1 and generated
// N-car trains (N = 1, 10, 50, 100; dynalist/deckgen/train_deck.hpp).
//
// The dense path for N = 50 and 100 takes minutes: it is registered only with
// DYNALIST_BENCH_LARGE=1. The sparse path (`--system-method sparse`: no dense eigen solve,
// the least-damped modes by shift-invert, Segment 4 by sparse direct solves) for every N.
// One speed of `dynalist sweep` by either path, and (DYNALIST_BENCH_LARGE=1) the whole sparse
// sweep of the 25-car train with 1e5 lb/ft couplers over 300 to 1000 ft/s.
#include <benchmark/benchmark.h>

#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "dynalist/cli/driver.hpp"
#include "dynalist/cli/options.hpp"
#include "dynalist/cli/sweep.hpp"
#include "dynalist/datafile/file_system.hpp"
#include "dynalist/datafile/tapes.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/deckgen/train_deck.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/report/listing.hpp"
#include "dynalist/request/syn_request.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "support/temp_folder.hpp"

// OpenBLAS's build configuration (bench/eigen_bench.cpp reports the kernel, "openblas_core").
extern "C" char* openblas_get_config(void);

namespace {

namespace fs = std::filesystem;
using namespace dynalist;

bool large_runs_enabled() {
  const char* v = std::getenv("DYNALIST_BENCH_LARGE");
  return v && std::string(v) == "1";
}

class Discard : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct DeckSource {
  std::string name;  // "sample1", "train10"
  std::string text;
  int cars = 0;      // 0 for Sample Problem 1
};

DeckSource sample1() { return {"sample1", read_text(std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat"), 0}; }

DeckSource train(int cars) {
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  return {"train" + std::to_string(cars), deckgen::train_deck(o), cars};
}

using dynalist::testing::TempFolder;

// dense: Segment 3 eigen + modal response; direct: the same with --response-method direct;
// sparse: --system-method sparse (no dense eigen solve).
enum class Path { dense, direct, sparse };

cli::Options bench_options(Path path) {
  cli::Options o;
  o.no_plots = true;
  if (path == Path::direct) o.response_method = solve::ResponseMethod::direct;
  if (path == Path::sparse) o.system_method = cli::SystemMethod::sparse;
  return o;
}

// One in-process run of a deck: what `dynalist --no-plots` holds, with the listing discarded; with
// `json`, the JSON written to a file in the run's folder as `--json F` writes it.
class Pipeline {
 public:
  Pipeline(const DeckSource& src, Path path, bool json = false)
      : options_(bench_options(path)),
        deck_(deck::parse_deck(src.text, src.name + ".dat", diags_)),
        fs_(datafile::write_behind(datafile::real_file_system())),  // as the CLI does
        tapes_(folder_.str(), *fs_),
        json_(json ? (folder_ / "results.json").string() : std::string(), null_, false),
        ctx_{options_, deck_, listing_, diags_, tapes_, json_, nullptr, 0} {
    tapes_.lock({.writes = true});
  }
  // Runs the cases of the given NTYPE (in deck order).
  void run(int ntype) {
    for (const auto& c : deck_.cases)
      if (c.ntype == ntype) run_case(c);
  }
  void run_all() {
    for (const auto& c : deck_.cases) run_case(c);
  }
  // The rest of the JSON document, as a run ends.
  void finish_json() { json_.finish({{"program", "dynalist"}, {"status", 0}}); }
  // The synthesised system of the first Segment 3 case, from the C.D.F. the Segment 1 cases wrote.
  solve::SystemModel system() {
    for (const auto& c : deck_.cases)
      if (c.ntype == 3) {
        const datafile::ComponentDataFile cdf = tapes_.read_cdf();
        return solve::synthesize(cdf.components, request::syn_request(*c.group, cdf.components).input);
      }
    throw std::runtime_error("the deck has no Segment 3 case");
  }

 private:
  void run_case(const deck::Case& c) {
    ++ctx_.case_number;
    switch (c.ntype) {
      case 1: cli::run_segment1(ctx_, c); break;
      case 2: cli::run_segment2(ctx_, c); break;
      case 3: cli::run_segment3(ctx_, c); break;
      case 4: cli::run_segment4(ctx_, c); break;
      default: break;
    }
  }

  TempFolder folder_;
  cli::Options options_;
  Diagnostics diags_;
  deck::Deck deck_;
  Discard discard_;
  std::ostream null_{&discard_};
  report::Listing listing_{null_};
  std::unique_ptr<datafile::FileSystem> fs_;
  datafile::Tapes tapes_;
  cli::ResultsJson json_;
  cli::RunContext ctx_;
};

void label_sizes(benchmark::State& state, const DeckSource& src) {
  if (src.cars == 0) return;
  deckgen::TrainDeckOptions o;
  o.cars = src.cars;
  const auto s = deckgen::train_sizes(o);
  state.counters["cars"] = src.cars;
  state.counters["dof"] = s.nindep;
  state.counters["nuncot"] = s.nuncot;
}

void parse_deck(benchmark::State& state, const DeckSource& src) {
  for (auto _ : state) {
    Diagnostics diags;
    deck::Deck d = deck::parse_deck(src.text, src.name + ".dat", diags);
    benchmark::DoNotOptimize(d.cases.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(src.text.size()));
  label_sizes(state, src);
}

void generate_deck(benchmark::State& state, int cars) {
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  for (auto _ : state) {
    std::string text = deckgen::train_deck(o);
    benchmark::DoNotOptimize(text.data());
  }
}

// COMGEN of one of Sample Problem 1's components (case 0 the car, case 1 the truck).
void comgen(benchmark::State& state, std::size_t case_index) {
  const DeckSource src = sample1();
  Diagnostics parse_diags;
  const deck::Deck d = deck::parse_deck(src.text, "sample1.dat", parse_diags);
  const deck::Case& c = d.cases.at(case_index);
  for (auto _ : state) {
    Diagnostics diags;
    model::ComgenResult r = model::build_comgen(*c.group, *c.comgen, c.update ? &*c.update : nullptr, diags);
    benchmark::DoNotOptimize(r.model.stiffness.data());
  }
}

void segment1(benchmark::State& state, const DeckSource& src) {
  Pipeline p(src, Path::dense);
  for (auto _ : state) p.run(1);
  label_sizes(state, src);
}

void segment3(benchmark::State& state, const DeckSource& src, Path path) {
  Pipeline p(src, path);
  p.run(1);
  for (auto _ : state) p.run(3);
  label_sizes(state, src);
}

void segment4(benchmark::State& state, const DeckSource& src, Path path) {
  Pipeline p(src, path);
  p.run(1);
  p.run(3);
  for (auto _ : state) p.run(4);
  label_sizes(state, src);
}

// LAPACK dgeev with both vector sets (jobvl = jobvr = 'V') on a train's own state matrix
// D = E^-1 F, E and F from Segment 3's synthesis and D by getrf/getrs of E: the baseline of the
// whole-run table in docs/performance.md, for the trains of 1e5 lb/ft couplers it measures.
void train_dgeev_both(benchmark::State& state, int cars) {
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  o.coupler_stiffness = 1e5;
  Pipeline p({"train" + std::to_string(cars), deckgen::train_deck(o), cars}, Path::dense);
  p.run(1);
  const solve::SystemModel system = p.system();
  if (!system.real) throw std::runtime_error("the train's system is not real");
  Mat e = system.E.re, d = system.F.re;
  const auto n = static_cast<lapack_int>(e.rows());
  std::vector<lapack_int> pivots(static_cast<std::size_t>(n));
  lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, e.data(), n, pivots.data());
  if (info == 0) info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, n, e.data(), n, pivots.data(), d.data(), n);
  if (info != 0) throw std::runtime_error("getrf/getrs failed on the train's E");
  for (auto _ : state) {
    Mat a = d, vl(n, n), vr(n, n);
    Vec wr(n), wi(n);
    info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'V', 'V', n, a.data(), n, wr.data(), wi.data(), vl.data(), n, vr.data(), n);
    if (info != 0) state.SkipWithError("dgeev failed");
    benchmark::DoNotOptimize(vr.data());
  }
  state.counters["n"] = n;
}

// Parse to listing and JSON text, no plots: what `dynalist --no-plots --json F DECK` does in-process.
void whole_deck(benchmark::State& state, const DeckSource& src, Path path) {
  for (auto _ : state) {
    Pipeline p(src, path, true);
    p.run_all();
    p.finish_json();
  }
  label_sizes(state, src);
}

// One speed of the sweep at 620 ft/s, near the trains' critical speed: every mode of the dense
// system (cli::sweep_sample) or its 10 rightmost (cli::sparse_sweep_sample).
void sweep_point(benchmark::State& state, const DeckSource& src, Path path) {
  Diagnostics diags;
  const std::vector<deck::Case> cases = deck::parse_deck(src.text, src.name + ".dat", diags).cases;
  for (auto _ : state) {
    const solve::SweepSample s = path == Path::sparse ? cli::sparse_sweep_sample(cases, 620, 10) : cli::sweep_sample(cases, 620);
    benchmark::DoNotOptimize(s.eigenvalues.data());
  }
  label_sizes(state, src);
}

// `dynalist sweep --system-method sparse --from 300 --to 1000 --no-sensitivities` (50 steps,
// every core, the bisection to 1e-6) of the 25-car train with 1e5 lb/ft couplers.
void sparse_sweep_train25(benchmark::State& state) {
  deckgen::TrainDeckOptions o;
  o.cars = 25;
  o.coupler_stiffness = 1e5;
  Diagnostics diags;
  const std::vector<deck::Case> cases = deck::parse_deck(deckgen::train_deck(o), "train25.dat", diags).cases;
  const solve::SweepEvaluator eval = [&](double v) { return cli::sparse_sweep_sample(cases, v, cli::kSweepLeastDamped); };
  for (auto _ : state) {
    const solve::TrackedSweep sweep = solve::run_sweep(eval, solve::velocity_grid(300, 1000, 50));
    const solve::CriticalSpeed c = solve::find_critical_speed(eval, sweep, 1e-6);
    state.counters["critical_speed"] = c.velocity;
  }
}

const bool registered = [] {
  const bool large = large_runs_enabled();
  benchmark::AddCustomContext("openblas_config", openblas_get_config());
  const char* coretype = std::getenv("OPENBLAS_CORETYPE");
  benchmark::AddCustomContext("OPENBLAS_CORETYPE", coretype ? coretype : "unset");
  std::vector<DeckSource> decks = {sample1()};
  for (int cars : {1, 10, 50, 100}) decks.push_back(train(cars));

  for (int cars : {1, 10, 50, 100})
    benchmark::RegisterBenchmark(("deckgen/train" + std::to_string(cars)).c_str(), generate_deck, cars)
        ->Unit(benchmark::kMicrosecond);
  for (int cars : {1, 10, 25, 50, 100})
    if (cars < 50 || large)
      benchmark::RegisterBenchmark(("eigen/train_dgeev_both/train" + std::to_string(cars) + "_k1e5").c_str(),
                                   train_dgeev_both, cars)
          ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("comgen/sample1_car", comgen, std::size_t{0})->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("comgen/sample1_truck", comgen, std::size_t{1})->Unit(benchmark::kMicrosecond);
  for (const auto& d : decks) {
    const bool dense_ok = d.cars < 50 || large;
    benchmark::RegisterBenchmark(("parse/" + d.name).c_str(), parse_deck, d)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("segment1/" + d.name).c_str(), segment1, d)->Unit(benchmark::kMillisecond);
    if (dense_ok) {
      benchmark::RegisterBenchmark(("segment3/dense/" + d.name).c_str(), segment3, d, Path::dense)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(("segment4/modal/" + d.name).c_str(), segment4, d, Path::dense)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(("segment4/direct/" + d.name).c_str(), segment4, d, Path::direct)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(("whole_deck/dense/" + d.name).c_str(), whole_deck, d, Path::dense)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
    }
    benchmark::RegisterBenchmark(("segment3/sparse/" + d.name).c_str(), segment3, d, Path::sparse)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("segment4/sparse/" + d.name).c_str(), segment4, d, Path::sparse)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("whole_deck/sparse/" + d.name).c_str(), whole_deck, d, Path::sparse)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    if (dense_ok)
      benchmark::RegisterBenchmark(("sweep_point/dense/" + d.name).c_str(), sweep_point, d, Path::dense)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("sweep_point/sparse/" + d.name).c_str(), sweep_point, d, Path::sparse)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  if (large)
    benchmark::RegisterBenchmark("sweep/sparse/train25_1e5", sparse_sweep_train25)
        ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
  return true;
}();

}  // namespace
