// Numerical faults of the dense eigen solution are reported as NumericalError naming the subject,
// on both backends: mismatched matrices, non-finite input, a dynamic matrix that
// overflows.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/eigen.hpp"

namespace dynalist::solve {
namespace {

void expect_fault(const Mat& e, const Mat& f, const std::string& message) {
  for (EigenBackend backend : {EigenBackend::eigen, EigenBackend::lapack}) {
    EigenOptions options;
    options.backend = backend;
    try {
      (void)solve_real(e, f, "component 7.00", options);
      ADD_FAILURE() << "no error for: " << message;
    } catch (const NumericalError& err) {
      const std::string what = err.what();
      EXPECT_NE(what.find(message), std::string::npos) << what;
      EXPECT_EQ(err.subject(), "component 7.00") << what;
    }
  }
}

TEST(EigenFaults, MismatchedMatricesAreRefused) {
  expect_fault(Mat::Identity(3, 3), Mat::Identity(2, 2), "not square of one size");
  expect_fault(Mat::Identity(2, 3), Mat::Identity(2, 3), "not square of one size");
}

TEST(EigenFaults, NonFiniteInputIsRefused) {
  Mat f = Mat::Identity(2, 2);
  f(0, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_fault(Mat::Identity(2, 2), f, "non-finite value");
  f(0, 1) = std::numeric_limits<double>::infinity();
  expect_fault(Mat::Identity(2, 2), f, "non-finite value");
}

TEST(EigenFaults, OverflowingDynamicMatrixIsRefused) {
  // E = 1e-300 I is regular (its pivots are all alike) but E^-1 F overflows.
  const Mat e = 1e-300 * Mat::Identity(2, 2);
  Mat f(2, 2);
  f << 0, 1e300, -1e300, 0;
  expect_fault(e, f, "E^-1 F is not finite");
}

}  // namespace
}  // namespace dynalist::solve
