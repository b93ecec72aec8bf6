// OpenBLAS's thread-count interface (declared in its cblas.h, which also declares every CBLAS
// function; the two calls are all core needs).
#include "dynalist/core/blas_threads.hpp"

extern "C" {
void openblas_set_num_threads(int num_threads);
int openblas_get_num_threads(void);
}

namespace dynalist::core {

int blas_threads() { return openblas_get_num_threads(); }

void set_blas_threads(int threads) { openblas_set_num_threads(threads < 1 ? 1 : threads); }

}  // namespace dynalist::core
