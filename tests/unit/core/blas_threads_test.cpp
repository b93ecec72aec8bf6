#include "dynalist/core/blas_threads.hpp"

#include <gtest/gtest.h>

namespace dynalist::core {
namespace {

TEST(BlasThreads, TheScopeSetsTheCountAndRestoresThePreviousOne) {
  const int before = blas_threads();
  {
    const ScopedBlasThreads one(1);
    EXPECT_EQ(blas_threads(), 1);
    {
      const ScopedBlasThreads two(2);
      EXPECT_EQ(blas_threads(), 2);
    }
    EXPECT_EQ(blas_threads(), 1);
  }
  EXPECT_EQ(blas_threads(), before);
}

TEST(BlasThreads, CountsBelowOneMeanOne) {
  const ScopedBlasThreads keep(blas_threads());
  set_blas_threads(0);
  EXPECT_EQ(blas_threads(), 1);
  set_blas_threads(-3);
  EXPECT_EQ(blas_threads(), 1);
}

}  // namespace
}  // namespace dynalist::core
