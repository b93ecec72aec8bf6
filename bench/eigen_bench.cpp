// Dense eigen solvers on damped-chain state matrices (N masses, state n = 2N): Eigen's
// EigenSolver/ComplexEigenSolver (right vectors; _both: left vectors too, from the inverse of the
// eigenvector matrix), raw LAPACKE dgeev/zgeev (_both: jobvl 'V'), and our dispatched solve_real /
// solve_complex (whole: LU of E, eigenvectors both sides, ordering, checks); and the sparse
// least_damped_modes on chains of n = 1600 and 5000 masses.
// Eigen at N >= 800 takes minutes: registered only when DYNALIST_BENCH_LARGE=1.
// No main() here: bench/main.cpp holds BENCHMARK_MAIN().
#include <benchmark/benchmark.h>

#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_matrices.hpp"
#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/least_damped.hpp"

extern "C" {
char* openblas_get_corename(void);
int openblas_get_num_threads(void);
}

namespace {

using namespace dynalist;

// Matrices are built once per size and shared by the cases.
const bench::Chain& chain(int masses) {
  static std::map<int, std::unique_ptr<bench::Chain>> cache;
  auto& slot = cache[masses];
  if (!slot) slot = std::make_unique<bench::Chain>(bench::damped_chain(masses));
  return *slot;
}

// D = E^-1 F as the LAPACK backend forms it: getrf of M, getrs on F's lower rows (the same bits).
template <class MatS>
MatS lapack_state_matrix(MatS m, MatS f) {
  const lapack_int n = static_cast<lapack_int>(m.rows()), cols = static_cast<lapack_int>(f.cols()),
                   ld = static_cast<lapack_int>(f.rows());
  std::vector<lapack_int> p(static_cast<std::size_t>(n));
  lapack_int info = 0;
  if constexpr (std::is_same_v<typename MatS::Scalar, double>) {
    info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, m.data(), n, p.data());
    if (info == 0) info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, cols, m.data(), n, p.data(), f.data() + n, ld);
  } else {
    info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, m.data(), n, p.data());
    if (info == 0) info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, cols, m.data(), n, p.data(), f.data() + n, ld);
  }
  if (info != 0) throw std::runtime_error("getrf/getrs failed on the chain's mass matrix");
  return f;
}
Mat lapack_state_matrix(const bench::Chain& ch) { return lapack_state_matrix(Mat(ch.m), bench::first_order(ch).f); }
CMat lapack_complex_state_matrix(const bench::Chain& ch) {
  return lapack_state_matrix(CMat(Mat(ch.m).cast<cplx>()), bench::complex_first_order(ch).f);
}

void set_size(benchmark::State& state, int masses) {
  state.counters["N"] = masses;
  state.counters["n"] = 2 * masses;
}

void eigen_real(benchmark::State& state) {
  const int masses = static_cast<int>(state.range(0));
  const Mat d = bench::state_matrix(chain(masses));
  for (auto _ : state) {
    Eigen::EigenSolver<Mat> es(d, true);
    if (es.info() != Eigen::Success) state.SkipWithError("EigenSolver did not converge");
    benchmark::DoNotOptimize(es.eigenvectors().data());
  }
  set_size(state, masses);
}

// With left vectors too, the way Eigen gives them: the rows of the inverse of the (pseudo-)
// eigenvector matrix. The Eigen baseline for solve_real's Eigen path, which delivers both sets.
void eigen_real_both(benchmark::State& state) {
  const int masses = static_cast<int>(state.range(0));
  const Mat d = bench::state_matrix(chain(masses));
  for (auto _ : state) {
    Eigen::EigenSolver<Mat> es(d, true);
    if (es.info() != Eigen::Success) state.SkipWithError("EigenSolver did not converge");
    const Mat left_rows = Eigen::PartialPivLU<Mat>(es.pseudoEigenvectors()).inverse();
    benchmark::DoNotOptimize(es.eigenvectors().data());
    benchmark::DoNotOptimize(left_rows.data());
  }
  set_size(state, masses);
}

// jobvl 'N': right vectors only (what numpy.linalg.eig asks for); 'V': both sets, which is what
// solve_real delivers, so the fair baseline for its overhead.
void lapack_dgeev(benchmark::State& state, char jobvl) {
  const int masses = static_cast<int>(state.range(0));
  const Mat d = lapack_state_matrix(chain(masses));
  const lapack_int n = static_cast<lapack_int>(d.rows());
  for (auto _ : state) {
    // Arrays allocated per solve, as numpy.linalg.eig and the whole solve do (and Eigen's solvers
    // above): first touches of fresh memory are part of a one-off solve's cost.
    Mat a = d, vl(jobvl == 'V' ? n : 1, jobvl == 'V' ? n : 1), vr(n, n);
    Vec wr(n), wi(n);
    const lapack_int info =
        LAPACKE_dgeev(LAPACK_COL_MAJOR, jobvl, 'V', n, a.data(), n, wr.data(), wi.data(), vl.data(), n, vr.data(), n);
    if (info != 0) state.SkipWithError("dgeev failed");
    benchmark::DoNotOptimize(vr.data());
  }
  set_size(state, masses);
}

void solve_real_whole(benchmark::State& state, solve::EigenBackend backend) {
  const int masses = static_cast<int>(state.range(0));
  const bench::Pencil p = bench::first_order(chain(masses));
  solve::EigenOptions o;
  o.backend = backend;
  std::string ran;
  for (auto _ : state) {
    const solve::EigenResult r = solve::solve_real(p.e, p.f, "bench", o);
    ran = solve::backend_name(r.used);
    benchmark::DoNotOptimize(r.modes.left.data());
  }
  state.SetLabel(ran);
  set_size(state, masses);
}

void eigen_complex(benchmark::State& state) {
  const int masses = static_cast<int>(state.range(0));
  const CMat d = bench::complex_state_matrix(chain(masses));
  for (auto _ : state) {
    Eigen::ComplexEigenSolver<CMat> es(d, true);
    if (es.info() != Eigen::Success) state.SkipWithError("ComplexEigenSolver did not converge");
    benchmark::DoNotOptimize(es.eigenvectors().data());
  }
  set_size(state, masses);
}

void eigen_complex_both(benchmark::State& state) {
  const int masses = static_cast<int>(state.range(0));
  const CMat d = bench::complex_state_matrix(chain(masses));
  for (auto _ : state) {
    Eigen::ComplexEigenSolver<CMat> es(d, true);
    if (es.info() != Eigen::Success) state.SkipWithError("ComplexEigenSolver did not converge");
    const CMat left_rows = Eigen::PartialPivLU<CMat>(es.eigenvectors()).inverse();
    benchmark::DoNotOptimize(left_rows.data());
  }
  set_size(state, masses);
}

void lapack_zgeev(benchmark::State& state, char jobvl) {
  const int masses = static_cast<int>(state.range(0));
  const CMat d = lapack_complex_state_matrix(chain(masses));
  const lapack_int n = static_cast<lapack_int>(d.rows());
  for (auto _ : state) {
    CMat a = d, vl(jobvl == 'V' ? n : 1, jobvl == 'V' ? n : 1), vr(n, n);
    CVec w(n);
    const lapack_int info =
        LAPACKE_zgeev(LAPACK_COL_MAJOR, jobvl, 'V', n, a.data(), n, w.data(), vl.data(), n, vr.data(), n);
    if (info != 0) state.SkipWithError("zgeev failed");
    benchmark::DoNotOptimize(vr.data());
  }
  set_size(state, masses);
}

void solve_complex_whole(benchmark::State& state, solve::EigenBackend backend) {
  const int masses = static_cast<int>(state.range(0));
  const bench::ComplexPencil p = bench::complex_first_order(chain(masses));
  solve::EigenOptions o;
  o.backend = backend;
  std::string ran;
  for (auto _ : state) {
    const solve::EigenResult r = solve::solve_complex(p.e, p.f, "bench", o);
    ran = solve::backend_name(r.used);
    benchmark::DoNotOptimize(r.modes.left.data());
  }
  state.SetLabel(ran);
  set_size(state, masses);
}

void least_damped(benchmark::State& state) {
  const int masses = static_cast<int>(state.range(0));
  const bench::Chain& ch = chain(masses);
  solve::LeastDampedOptions o;  // 10 modes, default shift spread
  solve::LeastDampedModes r;
  for (auto _ : state) {
    r = solve::least_damped_modes(ch.m, ch.c, ch.k, o, "bench");
    benchmark::DoNotOptimize(r.vectors.data());
  }
  state.counters["shifts"] = r.shifts;
  state.counters["solves"] = r.operator_applications;
  // Seconds per shift (one sparse LU and its Krylov-Schur iteration).
  state.counters["per_shift"] =
      benchmark::Counter(r.shifts, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["max_residual"] = r.residuals.size() ? r.residuals.maxCoeff() : 0.0;
  state.counters["n"] = masses;
}

struct Register {
  Register() {
    const char* large_env = std::getenv("DYNALIST_BENCH_LARGE");
    const bool large = large_env && std::string(large_env) == "1";
    benchmark::AddCustomContext("openblas_core", openblas_get_corename());
    benchmark::AddCustomContext("openblas_threads", std::to_string(openblas_get_num_threads()));
    benchmark::AddCustomContext("dynalist_lapack_crossover_real", std::to_string(solve::kLapackFromReal));
    benchmark::AddCustomContext("dynalist_lapack_crossover_complex", std::to_string(solve::kLapackFromComplex));
    using B = solve::EigenBackend;
    for (int masses : {16, 50, 100, 200, 400, 800, 1600}) {
      const bool eigen_ok = large || masses < 800;
      auto reg = [&](const std::string& name, auto fn) {
        benchmark::RegisterBenchmark(name.c_str(), fn)->Arg(masses)->Unit(benchmark::kMillisecond)->UseRealTime();
      };
      if (eigen_ok) reg("eigen/EigenSolver", eigen_real);
      if (eigen_ok) reg("eigen/EigenSolver_both", eigen_real_both);
      reg("eigen/LAPACKE_dgeev", [](benchmark::State& s) { lapack_dgeev(s, 'N'); });
      reg("eigen/LAPACKE_dgeev_both", [](benchmark::State& s) { lapack_dgeev(s, 'V'); });
      reg("eigen/solve_real", [](benchmark::State& s) { solve_real_whole(s, B::automatic); });
      if (eigen_ok) reg("eigen/solve_real_eigen", [](benchmark::State& s) { solve_real_whole(s, B::eigen); });
      reg("eigen/solve_real_lapack", [](benchmark::State& s) { solve_real_whole(s, B::lapack); });
      if (eigen_ok) reg("eigen/ComplexEigenSolver", eigen_complex);
      if (eigen_ok) reg("eigen/ComplexEigenSolver_both", eigen_complex_both);
      reg("eigen/LAPACKE_zgeev", [](benchmark::State& s) { lapack_zgeev(s, 'N'); });
      reg("eigen/LAPACKE_zgeev_both", [](benchmark::State& s) { lapack_zgeev(s, 'V'); });
      reg("eigen/solve_complex", [](benchmark::State& s) { solve_complex_whole(s, B::automatic); });
      if (eigen_ok) reg("eigen/solve_complex_eigen", [](benchmark::State& s) { solve_complex_whole(s, B::eigen); });
      reg("eigen/solve_complex_lapack", [](benchmark::State& s) { solve_complex_whole(s, B::lapack); });
    }
    for (int masses : {1600, 5000})
      benchmark::RegisterBenchmark("eigen/least_damped_modes", least_damped)
          ->Arg(masses)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->Iterations(1);
  }
} register_eigen_benchmarks;

}  // namespace
