#include "dynalist/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace dynalist::core {
namespace {

std::vector<double> squares_of_roots(std::size_t count, int threads) {
  std::vector<double> out(count);
  parallel_for(count, threads, [&](std::size_t i) { out[i] = std::sqrt(static_cast<double>(i)) * 3.7; });
  return out;
}

TEST(ParallelFor, EveryIndexRunsOnceWhateverTheThreadCount) {
  for (int threads : {0, 1, 2, 3, 8, 200}) {
    std::vector<std::atomic<int>> hits(97);
    parallel_for(hits.size(), threads, [&](std::size_t i) { hits[i]++; });
    for (std::size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << "threads " << threads << " i " << i;
  }
}

TEST(ParallelFor, ResultsAreTheSameBitsForAnyThreadCount) {
  auto one = squares_of_roots(1000, 1);
  for (int threads : {2, 4, 7}) EXPECT_EQ(squares_of_roots(1000, threads), one);
}

TEST(ParallelFor, UsesSeveralThreadsWhenAsked) {
  std::mutex m;
  std::set<std::thread::id> ids;
  std::atomic<int> inside{0};
  std::atomic<int> most{0};
  parallel_for(8, 4, [&](std::size_t) {
    int now = ++inside;
    for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    --inside;
    std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_GE(ids.size(), 2u);
  EXPECT_GE(most.load(), 2);
}

TEST(ParallelFor, RethrowsTheLowestFailingIndex) {
  for (int threads : {1, 2, 4}) {
    try {
      parallel_for(50, threads, [](std::size_t i) {
        if (i == 7 || i == 30) throw std::runtime_error("index " + std::to_string(i));
      });
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "index 7") << threads << " threads";
    }
  }
}

TEST(ParallelFor, NothingToDoIsFine) {
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_GE(default_threads(), 1);
}

}  // namespace
}  // namespace dynalist::core
