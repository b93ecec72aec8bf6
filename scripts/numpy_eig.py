#!/usr/bin/python3
"""numpy.linalg.eig on the damped-chain state matrices of bench/eigen_bench.cpp.

The generator of bench/bench_matrices.hpp is reproduced exactly here (SplitMix64, draws m_i, k_i,
c_i in that order, same chain assembly), so both programs time the very same matrices.
numpy.linalg.eig calls LAPACK dgeev/zgeev with right vectors only, like the raw LAPACKE cases.

  scripts/numpy_eig.py [N ...]        (default 16 50 100 200 400; add 800 1600 for the large ones)
  OPENBLAS_NUM_THREADS=1 scripts/numpy_eig.py   for one thread
Prints a table of median seconds over the repetitions.
"""
import statistics
import sys
import time

import numpy as np

MASK = (1 << 64) - 1
LOSS_FACTOR = 0.05  # bench::kLossFactor: complex stiffness K (1 + i eta)


class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def u(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        z ^= z >> 31
        return (z >> 11) * 2.0**-53


def damped_chain(masses, seed=1976):
    rng = SplitMix64(seed)
    m = np.zeros(masses)
    c = np.zeros((masses, masses))
    k = np.zeros((masses, masses))

    def link(a, i, v):
        a[i, i] += v
        if i > 0:
            a[i - 1, i - 1] += v
            a[i, i - 1] -= v
            a[i - 1, i] -= v

    for i in range(masses):
        m[i] = 1 + rng.u()
        kv = 1000 * (1 + rng.u())
        cv = 0.5 + rng.u()
        link(k, i, kv)
        link(c, i, cv)
    return m, c, k


def state_matrix(m, c, k, complex_stiffness=False):
    n = m.size
    kk = k * (1 + 1j * LOSS_FACTOR) if complex_stiffness else k
    d = np.zeros((2 * n, 2 * n), dtype=complex if complex_stiffness else float)
    d[:n, n:] = np.eye(n)
    d[n:, :n] = -kk / m[:, None]
    d[n:, n:] = -c / m[:, None]
    return d


def median_seconds(d, reps):
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        np.linalg.eig(d)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    sizes = [int(a) for a in sys.argv[1:]] or [16, 50, 100, 200, 400]
    try:
        from threadpoolctl import threadpool_info  # optional: which BLAS numpy uses
        info = "; ".join(f"{p.get('internal_api')} {p.get('num_threads')} threads" for p in threadpool_info())
    except ImportError:
        info = "threadpoolctl not installed"
    print(f"numpy {np.__version__}, BLAS: {info}")
    print(f"{'N':>6} {'n=2N':>6} {'real eig (s)':>14} {'complex eig (s)':>16}")
    for masses in sizes:
        m, c, k = damped_chain(masses)
        reps = 5 if masses <= 200 else (3 if masses <= 400 else 1)
        real = median_seconds(state_matrix(m, c, k), reps)
        cplx = median_seconds(state_matrix(m, c, k, True), reps)
        print(f"{masses:>6} {2 * masses:>6} {real:>14.4f} {cplx:>16.4f}", flush=True)


if __name__ == "__main__":
    main()
