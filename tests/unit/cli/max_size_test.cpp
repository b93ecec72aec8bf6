// --max-size reaches every size guard of Segment 1, the IGEN=0 builder's included: a component
// just past the default limit is refused without it and runs with it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& deck, const std::string& options, std::string& output) {
  const dynalist::testing::TempFolder folder("dynalist_max_size");
  const fs::path dir = folder.path();
  fs::create_directories(dir / "tapes");
  std::ofstream(dir / "deck.dat") << deck;
  const int status = dynalist::testing::run_command(std::string(DYNALIST_BINARY) + " " + options + " --tapes " +
                                                        (dir / "tapes").string() + " -o /dev/null --no-plots " +
                                                        (dir / "deck.dat").string(),
                                                    output);
  return status;
}

// NU = 100001 u-coordinates on one free p-coordinate: a tall PHI, cheap to solve.
const std::string kTallPhi =
    " TALL PHI\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=100001,NCON=0,NFREE=1,\n"
    " AMASS(1,1)=1.,STIFF(1,1)=4.,PHI(1,1)=1.,PHI(100001,1)=2.,$END\n $START NTYPE=5,$END\n";

TEST(MaxSize, RaisesTheDirectBuildersGuard) {
  std::string out;
  EXPECT_EQ(run(kTallPhi, "", out), 1) << out;
  EXPECT_NE(out.find("exceeds the size limit 100000"), std::string::npos) << out;
  EXPECT_EQ(run(kTallPhi, "--max-size 100001", out), 0) << out;
  EXPECT_EQ(out.find("error"), std::string::npos) << out;
}

// NCON and NFREE each within the limit, their sum (the matrix order) not: refused at the count
// before any matrix is sized, and --max-size moves that limit too.
TEST(MaxSize, BoundsTheOrderNconPlusNfree) {
  const std::string deck = " ORDER\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=1,NCON=3,NFREE=3,$END\n $START NTYPE=5,$END\n";
  std::string out;
  EXPECT_EQ(run(deck, "--max-size 5", out), 1) << out;
  EXPECT_NE(out.find("NCON+NFREE = 6 exceeds the size limit 5 (raise it with --max-size)"), std::string::npos) << out;
}

}  // namespace
