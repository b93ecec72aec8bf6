// The solver layer's BLAS and LAPACK headers (LAPACKE with std::complex as its complex types) and
// its one matrix product, BLAS gemm for real and complex column-major matrices.
#pragma once
#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <cblas.h>
#include <lapacke.h>

#include <cassert>
#include <type_traits>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve::detail {

inline lapack_int to_int(Eigen::Index v) { return static_cast<lapack_int>(v); }

// op(a): a, its plain transpose a^T, or its adjoint a^H (the transpose of a real a).
enum class Op { none, transpose, adjoint };

// c = op_a(a) op_b(b) + beta c (dgemm or zgemm, alpha 1), c already op_a(a)'s rows by op_b(b)'s
// columns. Blocks of a matrix are passed as they are, with its leading dimension.
template <class MatS>
void gemm(Op op_a, const Eigen::Ref<const MatS>& a, Op op_b, const Eigen::Ref<const MatS>& b, double beta,
          Eigen::Ref<MatS> c) {
  constexpr bool real = std::is_same_v<typename MatS::Scalar, double>;
  const auto blas_op = [](Op op) {
    return op == Op::none ? CblasNoTrans : op == Op::transpose || real ? CblasTrans : CblasConjTrans;
  };
  const Eigen::Index inner = op_a == Op::none ? a.cols() : a.rows();
  assert(c.rows() == (op_a == Op::none ? a.rows() : a.cols()) && c.cols() == (op_b == Op::none ? b.cols() : b.rows()) &&
         inner == (op_b == Op::none ? b.rows() : b.cols()));
  const lapack_int m = to_int(c.rows()), n = to_int(c.cols()), k = to_int(inner), lda = to_int(a.outerStride()),
                   ldb = to_int(b.outerStride()), ldc = to_int(c.outerStride());
  if constexpr (real) {
    cblas_dgemm(CblasColMajor, blas_op(op_a), blas_op(op_b), m, n, k, 1.0, a.data(), lda, b.data(), ldb, beta, c.data(),
                ldc);
  } else {
    const cplx one(1, 0), scaled(beta, 0);
    cblas_zgemm(CblasColMajor, blas_op(op_a), blas_op(op_b), m, n, k, &one, a.data(), lda, b.data(), ldb, &scaled,
                c.data(), ldc);
  }
}

}  // namespace dynalist::solve::detail
