// The thread count of the BLAS (OpenBLAS, under LAPACK's dgeev/dgees/zgeev and ARPACK) in one
// place. The last bits of OpenBLAS's results depend on its thread count in some kernels (the
// work is split differently), so an eigensolution, and everything after it, changes with it:
// the 10- and 25-car trains' listings, JSON and TAPE12 differ between OPENBLAS_NUM_THREADS=1
// and 2. dynalist therefore runs every BLAS call on one thread, whatever the environment says,
// and spreads work over threads above the BLAS instead (core::parallel_for, `--threads N`),
// where each thread computes whole results of its own.
#pragma once

namespace dynalist::core {

// The BLAS thread count every dynalist computation runs with: one, so that results are the
// same bits for any machine and any OPENBLAS_NUM_THREADS.
inline constexpr int kBlasThreads = 1;

// The number of threads the BLAS uses for a call made now (OpenBLAS's own setting, first read
// from OPENBLAS_NUM_THREADS or the core count when the library loads).
int blas_threads();

// Sets the BLAS thread count for the calls that follow, from every thread (a process-wide
// setting); values below 1 count as 1.
void set_blas_threads(int threads);

// Sets the BLAS thread count for its lifetime and restores the previous count when it ends: the
// commands hold one ScopedBlasThreads(kBlasThreads) around all their work. Not for concurrent use
// from several threads with different counts (the setting is process-wide).
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads) : previous_(blas_threads()) { set_blas_threads(threads); }
  ~ScopedBlasThreads() { set_blas_threads(previous_); }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_;
};

}  // namespace dynalist::core
