// Matrix vocabulary shared by every stage.
#pragma once
#include <complex>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace dynalist {

using cplx = std::complex<double>;
using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using CMat = Eigen::MatrixXcd;
using CVec = Eigen::VectorXcd;
using SpMat = Eigen::SparseMatrix<double>;     // column-major
using CSpMat = Eigen::SparseMatrix<cplx>;

}  // namespace dynalist
