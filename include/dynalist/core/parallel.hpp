// Work spread over threads above BLAS: each index writes only its own result slot, so the results
// are the same bits whatever the thread count.
#pragma once
#include <cstddef>
#include <functional>

namespace dynalist::core {

// The number of hardware threads, at least 1.
int default_threads();

// Runs body(i) for every i in [0, count) on at most `threads` workers (the calling thread is one of
// them; threads <= 1 runs everything in order on the calling thread). Indices are handed out in
// increasing order. When bodies throw, the remaining indices are skipped and the exception of the
// lowest failing index is rethrown, so the error reported does not depend on the thread count.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace dynalist::core
