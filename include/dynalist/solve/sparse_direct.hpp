// Sparse direct LU solves (SuiteSparse KLU behind this interface; no SuiteSparse header here).
// The pattern is analysed once (symbolic); each factor() is a fresh numeric factorisation
// with partial pivoting on that ordering, so a frequency sweep re-uses the ordering only.
#pragma once
#include <memory>
#include <string>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

// Complex square sparse system A x = b.
class ComplexSparseLu {
 public:
  // subject names the system in a NumericalError ("system", "component 2.00").
  explicit ComplexSparseLu(std::string subject = "system");
  ~ComplexSparseLu();
  ComplexSparseLu(const ComplexSparseLu&) = delete;
  ComplexSparseLu& operator=(const ComplexSparseLu&) = delete;

  // Symbolic analysis of A's pattern (A compressed, square). Throws NumericalError on failure.
  void analyze(const CSpMat& a);
  // Numeric factorisation; A must have the analysed pattern (re-analyses if it differs).
  // Throws NumericalError when A is singular (zero pivot or reciprocal pivot ratio < 1e-14).
  void factor(const CSpMat& a);
  // Solves for every column of b (after factor()).
  CMat solve(const CMat& b) const;
  double reciprocal_pivot_ratio() const { return rcond_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string subject_;
  double rcond_ = 0;
};

// Real square sparse system (the static-correction stiffness beta^T K beta).
class RealSparseLu {
 public:
  explicit RealSparseLu(std::string subject = "system");
  ~RealSparseLu();
  RealSparseLu(const RealSparseLu&) = delete;
  RealSparseLu& operator=(const RealSparseLu&) = delete;

  // Analyse and factor. Throws NumericalError when singular (as ComplexSparseLu::factor).
  void factor(const SpMat& a);
  Mat solve(const Mat& b) const;
  double reciprocal_pivot_ratio() const { return rcond_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string subject_;
  double rcond_ = 0;
};

// Smallest |pivot| / largest |pivot| accepted as non-singular.
inline constexpr double kSingularPivotRatio = 1e-14;

}  // namespace dynalist::solve
