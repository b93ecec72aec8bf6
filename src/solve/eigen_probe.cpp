// The chi^T F psi check by random probes (Freivalds), O(n^2) instead of the exact product's
// 6 n^3 (real) or 16 n^3 (complex) flops, a tenth of a whole 32 x 32 solve.
//
// With s_i = max(|lambda_i|, tolerance * max|lambda|) and A = S^-1/2 (X - Lambda) S^-1/2,
// X = chi^T F psi, every term |X_ij| / max(s_i, s_j) of off_diagonal_measure is at most |A_ij|
// (the larger of two numbers is at least their geometric mean), so the measure is at most
// ||A||_F. For a probe g with E[g g^H] = I, E ||A g||^2 = ||A||_F^2. A stage passes the basis when
// the mean of ||A g||^2 over its probes is at most (margin tolerance)^2. A failing basis
// (||A||_F > tolerance) passes a stage only if that mean falls below margin^2 of its expectation;
// A of rank one is the worst case, and the probability is then at most
//   stage 1, margin 1/100: 4.5e-12 = (3/10^4)^3 / 3!, by 3 complex Gaussian probes (the mean is
//     Gamma(3)/3) or 6 real ones (chi-square of 6 degrees over 6);
//   stage 2, margin 1/10, fresh probes: 4e-14 = 0.08^8 / 8!, by 8 complex or 16 real probes.
// Healthy bases estimate 1e-15 to 1e-10, 3 to 15 times their exact measure (the sample decks,
// damped chains up to n = 1600); the second stage takes the large ones (8e-11 at n = 1600) that
// the first would send to the exact product.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "eigen_internal.hpp"

namespace dynalist::solve::detail {
namespace {

struct Stage {
  int complex_probes, real_probes;
  double margin;
};
constexpr Stage kStages[] = {{3, 6, 1e-2}, {8, 16, 1e-1}};
// From this many rows a stage's probes go through each product together (each matrix read once);
// below it one at a time (Eigen's thin gemm costs more than its matrix-vector product there).
constexpr Eigen::Index kBatchRows = 128;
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
  // Drawn column by column, so a batch holds the same probes as single draws.
  CMat complex_gaussians(Eigen::Index rows, Eigen::Index cols) {
    CMat g(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double radius = std::sqrt(-std::log(uniform()));
        g(i, c) = std::polar(radius, kTwoPi * uniform());
      }
    return g;
  }
  // Standard normals, two per accepted point of Marsaglia's polar method (no sine or cosine).
  Mat real_gaussians(Eigen::Index rows, Eigen::Index cols) {
    Mat g(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index i = 0; i < rows; i += 2) {
        double x = 0, y = 0, r2 = 0;
        do {
          x = 2 * uniform() - 1;
          y = 2 * uniform() - 1;
          r2 = x * x + y * y;
        } while (r2 >= 1 || r2 == 0);
        const double factor = std::sqrt(-2.0 * std::log(r2) / r2);
        g(i, c) = x * factor;
        if (i + 1 < rows) g(i + 1, c) = y * factor;
      }
    return g;
  }

 private:
  std::uint64_t state_ = 0;
};

// The mean of ||A g||^2 over `count` complex probes.
double complex_mean(const PencilOps& pencil, const ModalBasis& modes, const Vec& root, int count, ProbeSource& source) {
  const Eigen::Index m = root.size(), batch = m >= kBatchRows ? count : 1;
  double sum = 0;
  for (Eigen::Index done = 0; done < count; done += batch) {
    const CMat u = root.asDiagonal() * source.complex_gaussians(m, batch);
    const CMat x_u = modes.left.transpose() * pencil.f_times(modes.right * u);
    sum += (root.asDiagonal() * (x_u - modes.eigenvalues.asDiagonal() * u)).squaredNorm();
  }
  return sum / count;
}

// A real F with exact conjugate pairs: X(i*, j*) = conj(X(i, j)), i* the partner of i. In the
// unitary real coordinates T (a pair j, j + 1: (e_j + e_j+1) / sqrt 2 and i (e_j - e_j+1) / sqrt 2;
// a real mode e_j) T^H A T = S^-1/2 (Q^T F P - Lambda_R) S^-1/2 is real, of the same Frobenius
// norm, with P = psi T (sqrt 2 Re psi_j, -sqrt 2 Im psi_j), Q = chi conj(T) (sqrt 2 Re chi_j,
// sqrt 2 Im chi_j) and Lambda_R's block [a -b; b a] for lambda_j = a + i b. Every product is then
// real.
class RealForm {
 public:
  RealForm(const PencilOps& pencil, const ModalBasis& modes, const std::vector<bool>& pair_second, const Vec& root)
      : pencil_(pencil), modes_(modes), pair_second_(pair_second), root_(root) {
    const Eigen::Index m = modes.eigenvalues.size();
    p_.resize(modes.right.rows(), m);
    q_.resize(modes.left.rows(), m);
    for (Eigen::Index j = 0; j < m; ++j) {
      if (paired(j)) {
        p_.col(j) = kSqrt2 * modes.right.col(j).real();
        p_.col(j + 1) = -kSqrt2 * modes.right.col(j).imag();
        q_.col(j) = kSqrt2 * modes.left.col(j).real();
        q_.col(j + 1) = kSqrt2 * modes.left.col(j).imag();
        ++j;
        continue;
      }
      if (modes.eigenvalues(j).imag() != 0 || !modes.right.col(j).imag().isZero(0.0) ||
          !modes.left.col(j).imag().isZero(0.0))
        return;  // a real mode with an imaginary part: not this pattern
      p_.col(j) = modes.right.col(j).real();
      q_.col(j) = modes.left.col(j).real();
    }
    valid_ = true;
  }

  bool valid() const { return valid_; }

  // The mean of ||A g||^2 over `count` real probes.
  double mean(int count, ProbeSource& source) const {
    const Eigen::Index m = root_.size(), batch = m >= kBatchRows ? count : 1;
    double sum = 0;
    for (Eigen::Index done = 0; done < count; done += batch) {
      const Mat u = root_.asDiagonal() * source.real_gaussians(m, batch);
      Mat x_u = q_.transpose() * pencil_.f_times_real(p_ * u);
      for (Eigen::Index j = 0; j < m; ++j) {  // - Lambda_R u
        const cplx lambda = modes_.eigenvalues(j);
        if (paired(j)) {
          x_u.row(j) -= lambda.real() * u.row(j) - lambda.imag() * u.row(j + 1);
          x_u.row(j + 1) -= lambda.imag() * u.row(j) + lambda.real() * u.row(j + 1);
          ++j;
        } else {
          x_u.row(j) -= lambda.real() * u.row(j);
        }
      }
      sum += (root_.asDiagonal() * x_u).squaredNorm();
    }
    return sum / count;
  }

 private:
  bool paired(Eigen::Index j) const {
    return j + 1 < modes_.eigenvalues.size() && pair_second_[static_cast<std::size_t>(j + 1)];
  }

  const PencilOps& pencil_;
  const ModalBasis& modes_;
  const std::vector<bool>& pair_second_;
  const Vec& root_;
  Mat p_, q_;
  bool valid_ = false;
};

}  // namespace

std::optional<double> probe_passes(const PencilOps& pencil, const ModalBasis& modes,
                                   const std::vector<bool>& pair_second, bool real_system, double tolerance) {
  const CVec& lambda = modes.eigenvalues;
  if (lambda.size() == 0) return 0.0;
  const Vec magnitude = magnitudes(lambda);
  const Vec s = magnitude.cwiseMax(tolerance * magnitude.maxCoeff());
  if (!(s.minCoeff() > 0)) return std::nullopt;  // no scale: only the exact product judges
  const Vec root = s.cwiseSqrt().cwiseInverse();
  std::optional<RealForm> real;
  if (real_system) real.emplace(pencil, modes, pair_second, root);
  ProbeSource source;  // one stream: the second stage's probes are fresh
  for (const Stage& stage : kStages) {
    const double mean = real && real->valid() ? real->mean(stage.real_probes, source)
                                              : complex_mean(pencil, modes, root, stage.complex_probes, source);
    const double estimate = std::sqrt(mean);
    if (estimate <= stage.margin * tolerance) return estimate;
  }
  return std::nullopt;
}

}  // namespace dynalist::solve::detail
