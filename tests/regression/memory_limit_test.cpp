// The memory estimate made before a case allocates (cli/memory_estimate.hpp) and the message of
// an allocation that fails anyway: NFREE=50000 refused at once at its card, --max-memory
// refusing Sample Problem 1, and a child process under a low address-space limit (ulimit -v,
// i.e. setrlimit(RLIMIT_AS)) refused by the estimate, or, with --max-memory lifting the
// estimate's limit, ending in the documented out-of-memory message that names the case.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "run_support.hpp"
#include "support/build_kind.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

// One component of NFREE free coordinates (each n x n matrix holds n^2 doubles).
fs::path free_component_deck(const TempFolder& tmp, int nfree) {
  const fs::path deck = tmp / "free.dat";
  std::ofstream(deck) << " FREE COMPONENT\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=1,NCON=0,NFREE=" << nfree
                      << ",\n STIFF(1,1)=1.,AMASS(1,1)=1.,PHI(1,1)=1.,$END\n $START NTYPE=5,$END\n";
  return deck;
}

int run_dynalist(const std::string& prefix, const std::string& args, std::string& output) {
  return run_command(prefix + std::string(DYNALIST_BINARY) + " --quiet --no-plots " + args, output);
}

TEST(MemoryLimit, FiftyThousandFreeCoordinatesAreRefusedAtOnceWithTheEstimate) {
  TempFolder tmp("memory");
  const fs::path deck = free_component_deck(tmp, 50000);
  std::string out;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(run_dynalist("", "--tapes " + tmp.str() + " -o " + (tmp / "free.lst").string() + " " + deck.string(), out), 1)
      << out;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  // 8 (3 n^2 + NU n) bytes of matrices and 16 complex matrices of order 2 NFREE: 2.38 TiB.
  EXPECT_NE(out.find("free.dat:3:39: error: the case needs about 2.38 TiB for its dense matrices (NU = 1, "
                     "NCON+NFREE = 50000, NFREE = 50000), more than the "),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(tmp / "TAPE10"));
}

TEST(MemoryLimit, ASmallMaxMemoryRefusesSampleProblem1AtItsCard) {
  TempFolder tmp("memory_sp1");
  std::string out;
  EXPECT_EQ(run_dynalist("", "--max-memory 1K --tapes " + tmp.str() + " -o " + (tmp / "sp1.lst").string() + " " +
                                 std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat",
                         out),
            1);
  // Case 1 (NU=7, NCON=4, NFREE=0: 608 bytes) fits; case 2 (COMNAM=2.00, IGEN=1) is refused at NFREE.
  EXPECT_NE(out.find("sample1.dat:56:39: error: the case needs about 2.00 KiB for its dense matrices (NU = 8, "
                     "NCON+NFREE = 8, NFREE = 0)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("more than the 1.00 KiB of memory available (--max-memory; --max-memory SIZE sets the limit)"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_dynalist("", "--max-memory 12X " + tmp.str() + "/sp1.dat", out), 1);
  EXPECT_NE(out.find("dynalist: error: --max-memory needs a size such as 512M or 4G, not '12X'"), std::string::npos) << out;
}

// A sanitized build reserves terabytes of address space for its shadow memory: it cannot run
// under an address-space limit at all.
TEST(MemoryLimit, ALowAddressSpaceLimitIsTheLimitTheEstimateUses) {
  if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer cannot run under RLIMIT_AS";
  TempFolder tmp("memory_rlimit");
  const fs::path deck = free_component_deck(tmp, 20000);
  std::string out;
  EXPECT_EQ(run_dynalist("ulimit -v 2097152 && ", "--tapes " + tmp.str() + " " + deck.string(), out), 1) << out;
  EXPECT_NE(out.find("free.dat:3:39: error: the case needs about "), std::string::npos) << out;
  EXPECT_NE(out.find("more than the 2.00 GiB of memory available (the address-space limit (RLIMIT_AS); "),
            std::string::npos)
      << out;
}

TEST(MemoryLimit, AnAllocationFailureUnderALowAddressSpaceLimitNamesTheCase) {
  if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer cannot run under RLIMIT_AS";
  TempFolder tmp("memory_bad_alloc");
  const fs::path deck = free_component_deck(tmp, 20000);  // 3.2 GB for each n x n matrix
  std::string out;
  EXPECT_EQ(run_dynalist("ulimit -v 2097152 && ", "--max-memory 1T --tapes " + tmp.str() + " " + deck.string(), out), 3)
      << out;
  EXPECT_NE(out.find("case 1: error: out of memory in Segment 1 (the model needs more memory than the machine or the "
                     "process's limits give)"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace dynalist::testing
