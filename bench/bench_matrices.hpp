// Deterministic test systems for the eigen benchmarks: an N-mass damped chain, fixed at one
// end. scripts/numpy_eig.py reproduces this generator exactly (SplitMix64, same draw order), so
// the numpy timings are on the very same matrices.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/LU>
#include <Eigen/SparseCore>

#include "dynalist/core/linalg.hpp"

namespace dynalist::bench {

// SplitMix64 (Steele, Lea, Flood 2014); u() in [0, 1) from the top 53 bits.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  double u() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

// Mass i: m_i = 1 + u; spring and damper i join mass i to mass i-1 (mass 0 to the ground):
// k_i = 1000 (1 + u), c_i = 0.5 + u, drawn in the order m_i, k_i, c_i for i = 0..N-1.
// Frequencies about 0.03-15 Hz, damping ratios about 0.1-20 %.
struct Chain {
  SpMat m, c, k;  // N x N, M diagonal, C and K tridiagonal
};

inline Chain damped_chain(int masses, std::uint64_t seed = 1976) {
  SplitMix64 rng(seed);
  std::vector<Eigen::Triplet<double>> tm, tc, tk;
  auto link = [](std::vector<Eigen::Triplet<double>>& t, int i, double v) {
    t.emplace_back(i, i, v);
    if (i > 0) {
      t.emplace_back(i - 1, i - 1, v);
      t.emplace_back(i, i - 1, -v);
      t.emplace_back(i - 1, i, -v);
    }
  };
  for (int i = 0; i < masses; ++i) {
    const double m = 1 + rng.u();
    const double k = 1000 * (1 + rng.u());
    const double c = 0.5 + rng.u();
    tm.emplace_back(i, i, m);
    link(tk, i, k);
    link(tc, i, c);
  }
  Chain ch{SpMat(masses, masses), SpMat(masses, masses), SpMat(masses, masses)};
  ch.m.setFromTriplets(tm.begin(), tm.end());
  ch.c.setFromTriplets(tc.begin(), tc.end());
  ch.k.setFromTriplets(tk.begin(), tk.end());
  return ch;
}

// First-order pencil E x' = F x, x = [q ; q']: E = blockdiag(I, M), F = [[0, I], [-K, -C]].
struct Pencil {
  Mat e, f;
};
inline Pencil first_order(const Chain& ch) {
  const Eigen::Index n = ch.m.rows();
  Pencil p{Mat::Zero(2 * n, 2 * n), Mat::Zero(2 * n, 2 * n)};
  p.e.topLeftCorner(n, n).setIdentity();
  p.e.bottomRightCorner(n, n) = Mat(ch.m);
  p.f.topRightCorner(n, n).setIdentity();
  p.f.bottomLeftCorner(n, n) = -Mat(ch.k);
  p.f.bottomRightCorner(n, n) = -Mat(ch.c);
  return p;
}

// Structural (hysteretic) damping makes the stiffness complex: K (1 + i eta).
constexpr double kLossFactor = 0.05;
struct ComplexPencil {
  CMat e, f;
};
inline ComplexPencil complex_first_order(const Chain& ch) {
  const Pencil p = first_order(ch);
  const Eigen::Index n = ch.m.rows();
  ComplexPencil c{p.e.cast<cplx>(), p.f.cast<cplx>()};
  c.f.bottomLeftCorner(n, n) *= cplx(1, kLossFactor);
  return c;
}

// The dynamic (state) matrices D = E^-1 F as the Eigen backend forms them: F's lower rows solved
// with FullPivLU of M (E = blockdiag(I, M)). A baseline must decompose the very bits the whole
// solve does: one ulp of difference changes the QR iteration's path and its time by several per
// cent. The LAPACK baselines form D with getrf/getrs as the LAPACK backend does (eigen_bench.cpp).
template <class MatS>
MatS eigen_state_matrix(const MatS& m, MatS f) {
  const Eigen::Index n = m.rows();
  const MatS lower = f.bottomRows(n);
  f.bottomRows(n) = Eigen::FullPivLU<MatS>(m).solve(lower);
  return f;
}
inline Mat state_matrix(const Chain& ch) { return eigen_state_matrix(Mat(ch.m), first_order(ch).f); }
inline CMat complex_state_matrix(const Chain& ch) {
  return eigen_state_matrix(CMat(Mat(ch.m).cast<cplx>()), complex_first_order(ch).f);
}

}  // namespace dynalist::bench
