// The kept real Schur form's balancing and E^-T solve (real_schur_form.hpp), by LAPACK's dgebak
// and dgetrs on the factors the eigen solve handed on.
#include "dynalist/solve/real_schur_form.hpp"

#include <type_traits>

#include "blas.hpp"

namespace dynalist::solve {
static_assert(std::is_same_v<lapack_int, int>, "RealSchurForm stores LAPACK integers as int");

using detail::to_int;

void RealSchurForm::balance_right(Mat& x) const {
  const lapack_int n = to_int(x.rows());
  LAPACKE_dgebak(LAPACK_COL_MAJOR, 'B', 'R', n, ilo, ihi, balance.data(), to_int(x.cols()), x.data(), n);
}

void RealSchurForm::balance_left(Mat& x) const {
  const lapack_int n = to_int(x.rows());
  LAPACKE_dgebak(LAPACK_COL_MAJOR, 'B', 'L', n, ilo, ihi, balance.data(), to_int(x.cols()), x.data(), n);
}

void RealSchurForm::solve_e_transposed(Mat& x) const {
  if (m_lu.rows() == 0 || x.cols() == 0) return;
  const lapack_int b = to_int(m_lu.rows());
  LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'T', b, to_int(x.cols()), m_lu.data(), b, m_pivots.data(),
                 x.data() + identity_rows,
                 to_int(x.rows()));
}

}  // namespace dynalist::solve
