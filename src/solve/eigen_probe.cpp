// The chi^T F psi check by random probes (Freivalds), O(n^2) instead of the exact product's
// 6 n^3 (real) or 16 n^3 (complex) flops, a tenth of a whole 32 x 32 solve.
//
// With s_i = max(|lambda_i|, tolerance * max|lambda|) and A = S^-1/2 (X - Lambda) S^-1/2,
// X = chi^T F psi, every term |X_ij| / max(s_i, s_j) of off_diagonal_measure is at most |A_ij|
// (the larger of two numbers is at least their geometric mean), so the measure is at most
// ||A||_F. For a probe g with E[g g^H] = I, E ||A g||^2 = ||A||_F^2. The mean of ||A g||^2 over
// the probes falls below ||A||_F^2 / 100^2 with probability at most 4.5e-12, A of rank one being
// the worst case: 3 complex Gaussian probes ((3/10^4)^3 / 3!), or 6 real ones for a real A
// (a chi-square of 6 degrees: (3/10^4)^3 / 3!). Healthy bases estimate 1e-15 to 1e-10 (the sample
// decks, damped chains up to n = 400), so a margin of 1000 would send many to the exact product.
#include <cmath>
#include <cstdint>
#include <limits>

#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

constexpr int kComplexProbes = 3;
constexpr int kRealProbes = 6;
constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kTwoPi = 6.283185307179586;

// Probe entries from a fixed-seed SplitMix64: the same probes in every run, so a verdict repeats.
class ProbeSource {
 public:
  double uniform() {  // (0, 1]
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    z ^= z >> 31U;
    return (static_cast<double>(z >> 11U) + 1.0) * 0x1.0p-53;
  }
  // Circular complex Gaussians: |g|^2 = -log u is Exp(1), the phase uniform; E |g|^2 = 1.
  CVec complex_gaussians(Eigen::Index rows) {
    CVec g(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const double radius = std::sqrt(-std::log(uniform()));
      g(i) = std::polar(radius, kTwoPi * uniform());
    }
    return g;
  }
  // Standard normals, two per accepted point of Marsaglia's polar method (no sine or cosine).
  Vec real_gaussians(Eigen::Index rows) {
    Vec g(rows);
    for (Eigen::Index i = 0; i < rows; i += 2) {
      double x = 0, y = 0, r2 = 0;
      do {
        x = 2 * uniform() - 1;
        y = 2 * uniform() - 1;
        r2 = x * x + y * y;
      } while (r2 >= 1 || r2 == 0);
      const double factor = std::sqrt(-2.0 * std::log(r2) / r2);
      g(i) = x * factor;
      if (i + 1 < rows) g(i + 1) = y * factor;
    }
    return g;
  }

 private:
  std::uint64_t state_ = 0;
};

double complex_probes(const PencilOps& pencil, const ModalBasis& modes, const Vec& root) {
  ProbeSource source;
  double sum = 0;
  for (int probe = 0; probe < kComplexProbes; ++probe) {  // matrix-vector products: faster than a thin gemm
    const CVec u = root.asDiagonal() * source.complex_gaussians(root.size());
    const CVec x_u = modes.left.transpose() * pencil.f_times(modes.right * u);
    sum += (root.asDiagonal() * (x_u - modes.eigenvalues.asDiagonal() * u)).squaredNorm();
  }
  return sum / kComplexProbes;
}

// A real F with exact conjugate pairs: X(i*, j*) = conj(X(i, j)), i* the partner of i. In the
// unitary real coordinates T (a pair j, j + 1: (e_j + e_j+1) / sqrt 2 and i (e_j - e_j+1) / sqrt 2;
// a real mode e_j) T^H A T = S^-1/2 (Q^T F P - Lambda_R) S^-1/2 is real, of the same Frobenius
// norm, with P = psi T (sqrt 2 Re psi_j, -sqrt 2 Im psi_j), Q = chi conj(T) (sqrt 2 Re chi_j,
// sqrt 2 Im chi_j) and Lambda_R's block [a -b; b a] for lambda_j = a + i b. Every product is then
// real. Returns -1 when a column breaks the pattern (a real mode with an imaginary part).
double real_form_probes(const PencilOps& pencil, const ModalBasis& modes, const std::vector<bool>& pair_second,
                        const Vec& root) {
  const Eigen::Index rows = modes.right.rows(), m = modes.eigenvalues.size();
  Mat p(rows, m), q(modes.left.rows(), m);
  for (Eigen::Index j = 0; j < m; ++j) {
    if (j + 1 < m && pair_second[static_cast<std::size_t>(j + 1)]) {
      p.col(j) = kSqrt2 * modes.right.col(j).real();
      p.col(j + 1) = -kSqrt2 * modes.right.col(j).imag();
      q.col(j) = kSqrt2 * modes.left.col(j).real();
      q.col(j + 1) = kSqrt2 * modes.left.col(j).imag();
      ++j;
      continue;
    }
    if (modes.eigenvalues(j).imag() != 0 || !modes.right.col(j).imag().isZero(0.0) ||
        !modes.left.col(j).imag().isZero(0.0))
      return -1;
    p.col(j) = modes.right.col(j).real();
    q.col(j) = modes.left.col(j).real();
  }
  ProbeSource source;
  double sum = 0;
  for (int probe = 0; probe < kRealProbes; ++probe) {
    const Vec u = root.cwiseProduct(source.real_gaussians(m));
    Vec x_u = q.transpose() * pencil.f_times_real(p * u);
    for (Eigen::Index j = 0; j < m; ++j) {
      const cplx lambda = modes.eigenvalues(j);
      if (j + 1 < m && pair_second[static_cast<std::size_t>(j + 1)]) {
        x_u(j) -= lambda.real() * u(j) - lambda.imag() * u(j + 1);
        x_u(j + 1) -= lambda.imag() * u(j) + lambda.real() * u(j + 1);
        ++j;
      } else {
        x_u(j) -= lambda.real() * u(j);
      }
    }
    sum += root.cwiseProduct(x_u).squaredNorm();
  }
  return sum / kRealProbes;
}

}  // namespace

double probe_off_diagonal(const PencilOps& pencil, const ModalBasis& modes, const std::vector<bool>& pair_second,
                          bool real_system, double tolerance) {
  const CVec& lambda = modes.eigenvalues;
  if (lambda.size() == 0) return 0;
  const Vec magnitude = magnitudes(lambda);
  const Vec s = magnitude.cwiseMax(tolerance * magnitude.maxCoeff());
  if (!(s.minCoeff() > 0)) return std::numeric_limits<double>::infinity();
  const Vec root = s.cwiseSqrt().cwiseInverse();
  const double mean = real_system ? real_form_probes(pencil, modes, pair_second, root) : -1;
  return std::sqrt(mean >= 0 ? mean : complex_probes(pencil, modes, root));
}

}  // namespace dynalist::solve::detail
