// The same bytes for any thread count: the 10- and 25-car trains of `dynalist train-deck`, whose
// dense eigen solution differed in its last bits between OPENBLAS_NUM_THREADS=1 and 2, run once
// with --threads 1 under OPENBLAS_NUM_THREADS=2 and once with --threads 2 under
// OPENBLAS_NUM_THREADS=1; the listing, the JSON and the three tapes must be equal byte for byte.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_support.hpp"
#include "support/build_kind.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

struct Outputs {
  std::string listing, json, tape10, tape11, tape12;
};

Outputs run_train(const fs::path& deck, const fs::path& folder, const std::string& environment, const std::string& threads) {
  fs::create_directories(folder);
  std::string output;
  const int status = run_command(environment + " " + std::string(DYNALIST_BINARY) + " --quiet --no-plots --threads " + threads +
                                     " --tapes " + folder.string() + " -o " + (folder / "train.lst").string() +
                                     " --json " + (folder / "train.json").string() + " " + deck.string(),
                                 output);
  EXPECT_EQ(status, 0) << output;
  return {read_file((folder / "train.lst").string()), read_file((folder / "train.json").string()),
          read_file((folder / "TAPE10").string()), read_file((folder / "TAPE11").string()),
          read_file((folder / "TAPE12").string())};
}

void expect_same_bytes_for_any_thread_count(int cars) {
  TempFolder tmp("threads");
  const fs::path deck = tmp / "train.dat";
  std::string output;
  ASSERT_EQ(run_command(std::string(DYNALIST_BINARY) + " train-deck --cars " + std::to_string(cars) + " -o " + deck.string(), output), 0)
      << output;
  const Outputs one = run_train(deck, tmp / "one", "OPENBLAS_NUM_THREADS=2", "1");
  const Outputs two = run_train(deck, tmp / "two", "OPENBLAS_NUM_THREADS=1", "2");
  ASSERT_GT(one.listing.size(), 10000u);
  EXPECT_TRUE(one.listing == two.listing) << cars << " cars: the listings differ";
  EXPECT_TRUE(one.json == two.json) << cars << " cars: the JSON differs";
  ASSERT_GT(one.tape12.size(), 1000u);
  EXPECT_TRUE(one.tape10 == two.tape10) << cars << " cars: TAPE10 differs";
  EXPECT_TRUE(one.tape11 == two.tape11) << cars << " cars: TAPE11 differs";
  EXPECT_TRUE(one.tape12 == two.tape12) << cars << " cars: TAPE12 differs";
}

TEST(ThreadCount, TenCarTrainGivesTheSameBytes) { expect_same_bytes_for_any_thread_count(10); }

TEST(ThreadCount, TwentyFiveCarTrainGivesTheSameBytes) {
  if (kSanitizedBuild) GTEST_SKIP() << "the 25-car train takes seconds: checked in the plain build";
  expect_same_bytes_for_any_thread_count(25);
}

}  // namespace
}  // namespace dynalist::testing
