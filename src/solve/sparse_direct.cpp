// KLU wrapper: the only file that includes SuiteSparse.
#include "dynalist/solve/sparse_direct.hpp"

#include <klu.h>

#include <vector>

#include "dynalist/core/error.hpp"

namespace dynalist::solve {
namespace {

// KLU wants non-const int arrays; keep our own copies of the pattern.
struct Pattern {
  std::vector<int> ap, ai;
  int n = 0;
  template <typename Sp>
  static Pattern of(const Sp& a) {
    Pattern p;
    p.n = static_cast<int>(a.rows());
    p.ap.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1);
    p.ai.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
    return p;
  }
  template <typename Sp>
  bool same(const Sp& a) const {
    if (a.rows() != n || static_cast<std::size_t>(a.nonZeros()) != ai.size()) return false;
    for (Eigen::Index j = 0; j <= a.cols(); ++j)
      if (a.outerIndexPtr()[j] != ap[j]) return false;
    for (std::size_t k = 0; k < ai.size(); ++k)
      if (a.innerIndexPtr()[k] != ai[k]) return false;
    return true;
  }
};

std::string status_text(int status) {
  switch (status) {
    case KLU_SINGULAR: return "matrix is singular";
    case KLU_OUT_OF_MEMORY: return "out of memory";
    case KLU_INVALID: return "invalid matrix";
    case KLU_TOO_LARGE: return "matrix too large";
    default: return "KLU status " + std::to_string(status);
  }
}

template <typename Sp>
void require_square_compressed(const Sp& a, const std::string& subject) {
  if (a.rows() != a.cols()) throw NumericalError(subject, "sparse solve of a non-square matrix");
  if (!a.isCompressed()) throw NumericalError(subject, "sparse solve needs a compressed matrix");
}

}  // namespace

struct ComplexSparseLu::Impl {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  Pattern pattern;
  ~Impl() {
    if (numeric) klu_z_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

ComplexSparseLu::ComplexSparseLu(std::string subject) : impl_(std::make_unique<Impl>()), subject_(std::move(subject)) {
  klu_defaults(&impl_->common);
}
ComplexSparseLu::~ComplexSparseLu() = default;

void ComplexSparseLu::analyze(const CSpMat& a) {
  require_square_compressed(a, subject_);
  Impl& m = *impl_;
  if (m.numeric) klu_z_free_numeric(&m.numeric, &m.common);
  if (m.symbolic) klu_free_symbolic(&m.symbolic, &m.common);
  m.pattern = Pattern::of(a);
  m.symbolic = klu_analyze(m.pattern.n, m.pattern.ap.data(), m.pattern.ai.data(), &m.common);
  if (!m.symbolic) throw NumericalError(subject_, "sparse symbolic analysis failed: " + status_text(m.common.status));
}

void ComplexSparseLu::factor(const CSpMat& a) {
  require_square_compressed(a, subject_);
  Impl& m = *impl_;
  if (!m.symbolic || !m.pattern.same(a)) analyze(a);
  if (m.numeric) klu_z_free_numeric(&m.numeric, &m.common);
  // std::complex<double> is laid out as KLU's (real, imag) pairs.
  std::vector<cplx> values(a.valuePtr(), a.valuePtr() + a.nonZeros());
  m.common.halt_if_singular = 1;
  m.numeric = klu_z_factor(m.pattern.ap.data(), m.pattern.ai.data(), reinterpret_cast<double*>(values.data()),
                           m.symbolic, &m.common);
  if (!m.numeric || m.common.status != KLU_OK)
    throw NumericalError(subject_, "sparse LU factorisation failed: " + status_text(m.common.status));
  if (!klu_z_rcond(m.symbolic, m.numeric, &m.common))
    throw NumericalError(subject_, "sparse LU pivot estimate failed: " + status_text(m.common.status));
  rcond_ = m.common.rcond;
  if (!(rcond_ >= kSingularPivotRatio))
    throw NumericalError(subject_, "matrix is singular to working precision (pivot ratio " + std::to_string(rcond_) + ")");
}

CMat ComplexSparseLu::solve(const CMat& b) const {
  const Impl& m = *impl_;
  if (!m.numeric) throw NumericalError(subject_, "sparse solve before factorisation");
  if (b.rows() != m.pattern.n) throw NumericalError(subject_, "sparse solve: right-hand side has the wrong size");
  CMat x = b;
  if (x.cols() == 0 || x.rows() == 0) return x;
  klu_common common = m.common;
  if (!klu_z_solve(m.symbolic, m.numeric, m.pattern.n, static_cast<int>(x.cols()), reinterpret_cast<double*>(x.data()),
                   &common))
    throw NumericalError(subject_, "sparse solve failed: " + status_text(common.status));
  return x;
}

struct RealSparseLu::Impl {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  Pattern pattern;
  ~Impl() {
    if (numeric) klu_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

RealSparseLu::RealSparseLu(std::string subject) : impl_(std::make_unique<Impl>()), subject_(std::move(subject)) {
  klu_defaults(&impl_->common);
}
RealSparseLu::~RealSparseLu() = default;

void RealSparseLu::factor(const SpMat& a) {
  require_square_compressed(a, subject_);
  Impl& m = *impl_;
  if (m.numeric) klu_free_numeric(&m.numeric, &m.common);
  if (m.symbolic) klu_free_symbolic(&m.symbolic, &m.common);
  m.pattern = Pattern::of(a);
  m.symbolic = klu_analyze(m.pattern.n, m.pattern.ap.data(), m.pattern.ai.data(), &m.common);
  if (!m.symbolic) throw NumericalError(subject_, "sparse symbolic analysis failed: " + status_text(m.common.status));
  std::vector<double> values(a.valuePtr(), a.valuePtr() + a.nonZeros());
  m.common.halt_if_singular = 1;
  m.numeric = klu_factor(m.pattern.ap.data(), m.pattern.ai.data(), values.data(), m.symbolic, &m.common);
  if (!m.numeric || m.common.status != KLU_OK)
    throw NumericalError(subject_, "sparse LU factorisation failed: " + status_text(m.common.status));
  if (!klu_rcond(m.symbolic, m.numeric, &m.common))
    throw NumericalError(subject_, "sparse LU pivot estimate failed: " + status_text(m.common.status));
  rcond_ = m.common.rcond;
  if (!(rcond_ >= kSingularPivotRatio))
    throw NumericalError(subject_, "matrix is singular to working precision (pivot ratio " + std::to_string(rcond_) + ")");
}

Mat RealSparseLu::solve(const Mat& b) const {
  const Impl& m = *impl_;
  if (!m.numeric) throw NumericalError(subject_, "sparse solve before factorisation");
  if (b.rows() != m.pattern.n) throw NumericalError(subject_, "sparse solve: right-hand side has the wrong size");
  Mat x = b;
  if (x.cols() == 0 || x.rows() == 0) return x;
  klu_common common = m.common;
  if (!klu_solve(m.symbolic, m.numeric, m.pattern.n, static_cast<int>(x.cols()), x.data(), &common))
    throw NumericalError(subject_, "sparse solve failed: " + status_text(common.status));
  return x;
}

}  // namespace dynalist::solve
