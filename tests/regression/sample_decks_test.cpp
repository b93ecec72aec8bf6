// The other sample problems end to end: SP2 and SP3 from the C.D.F. SP1 leaves (one tapes
// folder, as the manual runs them), SP4/SP5 against their independent eigenvalues, --check of
// every deck, and restart from a saved C.D.F. in a second run.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <filesystem>

#include "run_support.hpp"

namespace fs = std::filesystem;

namespace dynalist::testing {
namespace {

// Samples 2 and 3 start from the C.D.F. Sample 1 leaves: --check looks for it in the tapes folder.
TEST(SampleDecks, CheckUnderstandsEveryDeck) {
  TempFolder tapes("sp_check");
  ASSERT_EQ(run_deck("decks/sample1.dat", tapes.path(), tapes.path()).status, 0);
  for (int k = 1; k <= 5; ++k) {
    std::string out;
    std::string deck = "decks/sample" + std::to_string(k) + ".dat";
    int status = run_command("cd " + std::string(DYNALIST_SOURCE_DIR) + " && " + DYNALIST_BINARY + " --check --tapes " +
                                 tapes.path().string() + " " + deck,
                             out);
    EXPECT_EQ(status, 0) << deck << "\n" << out;
    EXPECT_NE(out.find("START NTYPE = "), std::string::npos) << deck << "\n" << out.substr(0, 2000);
    EXPECT_EQ(out.find("warning"), std::string::npos) << deck << "\n" << out.substr(0, 2000);
  }
  // Without Sample 1's tapes, Sample 2's first case (EDITT DELETE) has no C.D.F. to edit.
  const TempFolder empty("sp_check_empty");
  std::string out;
  EXPECT_EQ(run_command("cd " + std::string(DYNALIST_SOURCE_DIR) + " && " + DYNALIST_BINARY + " --check --tapes " +
                            empty.path().string() + " decks/sample2.dat",
                        out),
            1);
  EXPECT_NE(out.find("decks/sample2.dat:2:2: error: Segment 2 (case 1) needs a component data file"), std::string::npos)
      << out.substr(0, 2000);
}

TEST(SampleDecks, OneTwoThreeInSequenceShareTheTapes) {
  TempFolder tapes("sp123");
  DeckRun sp1 = run_deck("decks/sample1.dat", tapes.path(), tapes.path());
  ASSERT_EQ(sp1.status, 0) << sp1.output;
  DeckRun sp2 = run_deck("decks/sample2.dat", tapes.path(), tapes.path());
  ASSERT_EQ(sp2.status, 0) << sp2.output;
  EXPECT_NE(sp2.listing.find("COMPONENT 2.00 HAS BEEN DELETED FROM THE COMPONENT DATA FILE"), std::string::npos);
  EXPECT_NE(sp2.listing.find("UPDATE"), std::string::npos) << "revised truck elements are marked";
  // Stiffer truck: a different system, still 32 eigenvalues.
  EXPECT_EQ(sp2.json["cases"][2]["ncolt"], 32);
  EXPECT_NE(sp2.json["cases"][2]["eigenvalues"], sp1.json["cases"][2]["eigenvalues"]);

  DeckRun sp3 = run_deck("decks/sample3.dat", tapes.path(), tapes.path());
  ASSERT_EQ(sp3.status, 0) << sp3.output;
  const auto& sys3 = sp3.json["cases"][3];  // cases: EDITT, COMPO, EDITT, SYN, SHAKE
  ASSERT_EQ(sys3["ntype"], 3);
  // NCOLT = 2 (sum NCON - NROWG) + sum NMODE2 = 2 (2 + 4 + 2 - 4) + (0 + 8 + 8)
  EXPECT_EQ(sys3["ncolt"], 24);
  EXPECT_TRUE(sys3["truncated"].get<bool>());
  // Truncation keeps the low-frequency modes close to SP1's exact ones.
  const auto& exact = sp1.json["cases"][2]["complex_modes"];
  const auto& trunc = sys3["complex_modes"];
  for (int k = 0; k < 5; ++k) {
    double fe = exact[k]["frequency_hz"].get<double>(), ft = trunc[k]["frequency_hz"].get<double>();
    EXPECT_NEAR(ft, fe, 2e-3 * fe) << "mode " << k + 1;
  }
  const auto& shake = sp3.json["cases"][4];
  EXPECT_TRUE(shake["static_correction"].get<bool>());
  ASSERT_EQ(shake["psd"].size(), 3u);
  EXPECT_GT(shake["psd"][0]["rms"].get<double>(), 0.0);
  EXPECT_NE(sp3.listing.find("MEDIAN POWER FREQUENCY"), std::string::npos);
}

TEST(SampleDecks, RestartFromASavedComponentDataFile) {
  TempFolder first("restart1"), second("restart2");
  DeckRun sp1 = run_deck("decks/sample1.dat", first.path(), first.path());
  ASSERT_EQ(sp1.status, 0);
  // SP1 leaves the latest C.D.F. on TAPE 10; a later run mounts it as TAPE10.
  fs::copy_file(first.path() / "TAPE10", second.path() / "TAPE10");
  DeckRun sp2 = run_deck("decks/sample2.dat", second.path(), second.path());
  ASSERT_EQ(sp2.status, 0) << sp2.output;
  EXPECT_EQ(sp2.json["cases"][2]["components"], nlohmann::json({"2.00", "1.00", "2.00"}));
}

TEST(SampleDecks, SampleFourEigenvaluesAreTheRootsOfTheChain) {
  TempFolder tapes("sp4");
  DeckRun r = run_deck("decks/sample4.dat", tapes.path(), tapes.path());
  ASSERT_EQ(r.status, 0) << r.output;
  // Independent truth: det(K + s C + s^2 M) = 0 via the companion form built here.
  Eigen::Matrix4d M = Eigen::Vector4d(1, 1, .5, .3).asDiagonal(), C, K;
  C << .03, -.01, 0, 0, -.01, .02, -.01, 0, 0, -.01, .02, -.01, 0, 0, -.01, .01;
  K << 2, -1, 0, 0, -1, 2, -1, 0, 0, -1, 2, -1, 0, 0, -1, 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 8);
  A.topRightCorner(4, 4).setIdentity();
  A.bottomLeftCorner(4, 4) = -M.inverse() * K;
  A.bottomRightCorner(4, 4) = -M.inverse() * C;
  Eigen::VectorXcd roots = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  const auto& ev = r.json["cases"][0]["eigenvalues"];
  ASSERT_EQ(ev.size(), 8u);
  for (const auto& e : ev) {
    std::complex<double> s(e[0].get<double>(), e[1].get<double>());
    double best = 1e300;
    for (int k = 0; k < 8; ++k) best = std::min(best, std::abs(roots[k] - s));
    EXPECT_LT(best, 1e-10 * std::abs(s)) << s;
  }
  EXPECT_NE(r.listing.find("THE EIGENVECTORS DIAGONALIZE THE DYNAMIC MATRIX"), std::string::npos);
}

TEST(SampleDecks, SampleFiveUpdatesTheFourthMass) {
  TempFolder tapes("sp5");
  DeckRun r = run_deck("decks/sample5.dat", tapes.path(), tapes.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.json["cases"][0]["component"], "2.00");
  EXPECT_NE(r.listing.find("AMASS(4,4) UPDATED FROM 3.000E-01 TO 5.000E-01"), std::string::npos);
  // m4 = 0.5 changes the modes: compare with SP4 run in another folder.
  TempFolder other("sp5b");
  DeckRun sp4 = run_deck("decks/sample4.dat", other.path(), other.path());
  EXPECT_NE(sp4.json["cases"][0]["eigenvalues"], r.json["cases"][0]["eigenvalues"]);
}

}  // namespace
}  // namespace dynalist::testing
