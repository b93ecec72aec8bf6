// The sparse system path (--system-method sparse) against the dense one through the real
// executable: the same assembled block on the M.D.F. (Sample Problems 1 and 3); on N-car trains
// every frequency curve against the dense path's (modal at 3 cars, direct at 10) relative to the
// curve's largest amplitude, and the least-damped modes among the dense eigenvalues.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <iterator>
#include <numbers>

#include "dynalist/datafile/format.hpp"
#include "dynalist/deckgen/train_deck.hpp"
#include "run_support.hpp"

namespace dynalist::testing {
namespace {

using cd = std::complex<double>;

solve::ModalData read_tape12(const std::filesystem::path& tapes) {
  std::ifstream in(tapes / "TAPE12", std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return datafile::decode_mdf(bytes, "TAPE12");
}

double max_abs_difference(const SpMat& a, const SpMat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  const SpMat d = a - b;
  double m = 0;
  for (Eigen::Index k = 0; k < d.nonZeros(); ++k) m = std::max(m, std::abs(d.valuePtr()[k]));
  return m;
}

// The whole assembled block, entry by entry (beta by two LU routes: rounding only).
void expect_same_block(const solve::ModalData& dense, const solve::ModalData& sparse) {
  EXPECT_EQ(max_abs_difference(dense.phi, sparse.phi), 0.0);
  EXPECT_EQ(max_abs_difference(dense.mass, sparse.mass), 0.0);
  EXPECT_EQ(max_abs_difference(dense.damping, sparse.damping), 0.0);
  EXPECT_EQ(max_abs_difference(dense.stiffness, sparse.stiffness), 0.0);
  EXPECT_LT(max_abs_difference(dense.beta, sparse.beta), 1e-13);
  EXPECT_GT(dense.eigenvalues.size(), 0);
  EXPECT_EQ(sparse.eigenvalues.size(), 0);  // the sparse M.D.F. holds no modes
  EXPECT_EQ(sparse.u_vectors.rows(), sparse.nu);
}

TEST(SparsePath, SampleProblemsOneAndThreeWriteTheSameAssembledSystem) {
  TempFolder dense("sparse_sp_dense"), sparse("sparse_sp_sparse");
  DeckRun d1 = run_deck("decks/sample1.dat", dense.path(), dense.path());
  DeckRun s1 = run_deck("decks/sample1.dat", sparse.path(), sparse.path(), "--no-plots --system-method sparse");
  ASSERT_EQ(d1.status, 0) << d1.output;
  ASSERT_EQ(s1.status, 0) << s1.output;
  expect_same_block(read_tape12(dense.path()), read_tape12(sparse.path()));
  EXPECT_EQ(s1.json["cases"][2]["system_method"], "sparse");
  EXPECT_EQ(s1.json["cases"][3]["method"], "direct");
  EXPECT_EQ(d1.json["cases"][3]["method"], "modal");

  DeckRun d3 = run_deck("decks/sample3.dat", dense.path(), dense.path());
  DeckRun s3 = run_deck("decks/sample3.dat", sparse.path(), sparse.path(), "--no-plots --system-method sparse");
  ASSERT_EQ(d3.status, 0) << d3.output;
  ASSERT_EQ(s3.status, 0) << s3.output;
  expect_same_block(read_tape12(dense.path()), read_tape12(sparse.path()));
  EXPECT_TRUE(read_tape12(dense.path()).truncated);  // SP3 keeps 8 truck modes: dense is truncated
}

// u(f) as amplitude e^{-i lag}.
std::vector<cd> curve(const nlohmann::json& c) {
  std::vector<cd> out;
  const auto& amp = c["amplitude"];
  const auto& lag = c["phase_lag_deg"];
  for (std::size_t k = 0; k < amp.size(); ++k)
    out.push_back(std::polar(amp[k].get<double>(), -lag[k].get<double>() * std::numbers::pi / 180.0));
  return out;
}

const nlohmann::json* case_of(const nlohmann::json& run, int ntype) {
  for (const auto& c : run["cases"])
    if (c["ntype"] == ntype) return &c;
  return nullptr;
}

struct TrainRuns {
  DeckRun dense, sparse;
  const nlohmann::json *dense4 = nullptr, *sparse4 = nullptr, *dense3 = nullptr, *sparse3 = nullptr;
};

// The N-car deck through dense Segment 3 (with `dense_extra`) and --system-method sparse.
TrainRuns run_train(int cars, const std::string& dense_extra, TempFolder& work) {
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  const auto deck = work.path() / "train.dat";
  { std::ofstream(deck) << deckgen::train_deck(o); }
  const auto dense_tapes = work.path() / "dense", sparse_tapes = work.path() / "sparse";
  std::filesystem::create_directories(dense_tapes);
  std::filesystem::create_directories(sparse_tapes);
  TrainRuns r;
  r.dense = run_deck(deck.string(), dense_tapes, dense_tapes, "--no-plots " + dense_extra);
  r.sparse = run_deck(deck.string(), sparse_tapes, sparse_tapes, "--no-plots --system-method sparse --least-damped 10");
  r.dense4 = case_of(r.dense.json, 4);
  r.sparse4 = case_of(r.sparse.json, 4);
  r.dense3 = case_of(r.dense.json, 3);
  r.sparse3 = case_of(r.sparse.json, 3);
  return r;
}

// Every frequency curve within tol of the curve's largest amplitude.
void expect_same_curves(const TrainRuns& r, double tol, int nfreq) {
  ASSERT_EQ(r.dense.status, 0) << r.dense.output;
  ASSERT_EQ(r.sparse.status, 0) << r.sparse.output;
  ASSERT_TRUE(r.dense4 && r.sparse4);
  EXPECT_EQ((*r.sparse4)["method"], "direct");
  const auto& dc = (*r.dense4)["frequency_response"];
  const auto& sc = (*r.sparse4)["frequency_response"];
  ASSERT_EQ(dc.size(), sc.size());
  ASSERT_GE(dc.size(), 3u);
  for (std::size_t i = 0; i < dc.size(); ++i) {
    const auto a = curve(dc[i]), b = curve(sc[i]);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), static_cast<std::size_t>(nfreq + 1));
    double peak = 0, worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) peak = std::max(peak, std::abs(a[k]));
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    ASSERT_GT(peak, 0.0);
    EXPECT_LT(worst, tol * peak) << "curve u" << dc[i]["u"];
  }
  ASSERT_EQ((*r.dense4)["periodic"].size(), (*r.sparse4)["periodic"].size());
}

TEST(SparsePath, ThreeCarTrainAgreesWithTheDenseModalPath) {
  TempFolder work("sparse_train3");
  const TrainRuns r = run_train(3, "", work);
  ASSERT_TRUE(r.dense4);
  EXPECT_EQ((*r.dense4)["method"], "modal");
  expect_same_curves(r, 1e-6, deckgen::TrainDeckOptions{}.nfreq);
}

// Five cars: their 20 wheelsets repeat one mode to 1e-14, which once joined members of different
// conjugate pairs (condition 1e19, curves off by 1e-5 of their peak); pairs are now ordered as
// units (src/solve/eigen_basis.cpp) and LAPACK's left vectors biorthogonalised per cluster.
TEST(SparsePath, FiveCarTrainAgreesWithTheDenseModalPath) {
  TempFolder work("sparse_train5m");
  expect_same_curves(run_train(5, "", work), 1e-6, deckgen::TrainDeckOptions{}.nfreq);
}

// Ten cars: nine modes near -5.7 -+ 22.6i (3.6 Hz) are nearly defective (eigenvalue condition
// 1.2e11; numpy's dgeev on the same M, C, K: cond(V) = 9.9e11). Their separate modal terms cancel
// to O(1) (the curves were off by up to 100% of their peak); the M.D.F.'s near-defective blocks
// (Schur form, docs/theory.md) bring the worst curve to 1e-9 of its peak. The JSON names them.
TEST(SparsePath, TenCarTrainAgreesWithTheDenseModalPath) {
  TempFolder work("sparse_train10m");
  const TrainRuns r = run_train(10, "", work);
  // 1e-6 would do for the response curves; 1e-8 also catches a cluster that leaves its neighbourhood out (4e-8).
  expect_same_curves(r, 1e-8, deckgen::TrainDeckOptions{}.nfreq);
  ASSERT_TRUE(r.dense3);
  const auto& blocks = (*r.dense3)["near_defective_blocks"];
  ASSERT_GE(blocks.size(), 2u);
  double worst = 0;
  for (const auto& b : blocks) worst = std::max(worst, b["condition"].get<double>());
  EXPECT_GT(worst, 1e10);
  // The listing says so after the system's eigenvalue table.
  EXPECT_NE(r.dense.listing.find(" NEARLY DEFECTIVE MODES, KEPT AS ONE BLOCK EACH FOR THE MODAL RESPONSE"),
            std::string::npos);
  EXPECT_NE(r.dense.listing.find("(LARGEST EIGENVALUE CONDITION 1.1"), std::string::npos);
}

TEST(SparsePath, TenCarTrainEqualsTheDirectSolveOfTheDenseMdfAndFindsTheLeastDampedModes) {
  TempFolder work("sparse_train10");
  const TrainRuns r = run_train(10, "--response-method direct", work);
  expect_same_curves(r, 1e-9, deckgen::TrainDeckOptions{}.nfreq);

  // Every least-damped eigenvalue is a dense system eigenvalue, and none is missed: at most the
  // other nine dense eigenvalues lie to the right of the deepest one reported.
  ASSERT_TRUE(r.dense3 && r.sparse3);
  std::vector<cd> dense_values;
  for (const auto& e : (*r.dense3)["eigenvalues"]) dense_values.emplace_back(e[0].get<double>(), e[1].get<double>());
  const auto& found = (*r.sparse3)["least_damped"];
  ASSERT_EQ(found.size(), 10u);
  double deepest = 0;
  for (const auto& m : found) {
    const cd lam(m["eigenvalue"][0].get<double>(), m["eigenvalue"][1].get<double>());
    deepest = std::min(deepest, lam.real());
    double nearest = INFINITY;
    for (const cd& v : dense_values) nearest = std::min(nearest, std::abs(v - lam));
    EXPECT_LT(nearest, 1e-6 * std::max(1.0, std::abs(lam))) << lam;
  }
  int right_of = 0;
  for (const cd& v : dense_values)
    if (v.real() > deepest + 1e-6 * std::max(1.0, std::abs(v))) ++right_of;
  EXPECT_LE(right_of, 9);
}

TEST(SparsePath, MoreLeastDampedModesThanTheSystemHasListsThemAllAndSaysSo) {
  // 1 and 2 cars: --least-damped 1000 is more than twice their independent coordinates.
  for (int cars : {1, 2}) {
    TempFolder work("sparse_all_modes");
    deckgen::TrainDeckOptions o;
    o.cars = cars;
    o.nfreq = 1;
    o.periodic = false;
    const auto deck = work.path() / "train.dat";
    { std::ofstream(deck) << deckgen::train_deck(o); }
    const DeckRun r = run_deck(deck.string(), work.path(), work.path(), "--no-plots --system-method sparse --least-damped 1000");
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json* s3 = case_of(r.json, 3);
    ASSERT_TRUE(s3);
    const int all = 2 * (*s3)["dof"].get<int>();
    EXPECT_EQ((*s3)["least_damped"].size(), static_cast<std::size_t>(all));
    const std::string warning = "--least-damped 1000 asks for more eigenvalues than the system has (" +
                                std::to_string(all) + "): all " + std::to_string(all) + " are found";
    EXPECT_NE(r.output.find(warning), std::string::npos) << r.output;
    EXPECT_NE(r.listing.find(" THE " + std::to_string(all) + " LEAST-DAMPED EIGENVALUES WERE ASKED FOR"), std::string::npos);
  }
}

}  // namespace
}  // namespace dynalist::testing
