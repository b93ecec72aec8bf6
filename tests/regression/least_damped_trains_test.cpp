// The sparse path's least-damped (rightmost) modes of N-car trains against the dense path's
// eigenvalues of the same deck, through the real executable: over a grid of train lengths and
// coupler stiffnesses (weak couplers give clusters of nearly equal eigenvalues, one per car),
// the 10 rightmost dense eigenvalues are exactly the ones found, each to 1e-8 relative, with no
// warning; and the same on a 25-car train with soft couplers. Heavily damped soft couplers: the
// overdamped cluster found once each.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <fstream>
#include <vector>

#include "dynalist/deckgen/train_deck.hpp"
#include "support/build_kind.hpp"
#include "run_support.hpp"

namespace dynalist::testing {
namespace {

using cd = std::complex<double>;

const nlohmann::json& segment3(const nlohmann::json& run) {
  for (const auto& c : run.at("cases"))
    if (c.at("ntype") == 3) return c;
  throw std::runtime_error("no Segment 3 case");
}

// Eigenvalues by decreasing real part, then increasing imaginary part.
std::vector<cd> rightmost_first(std::vector<cd> v) {
  std::stable_sort(v.begin(), v.end(), [](cd a, cd b) { return a.real() != b.real() ? a.real() > b.real() : a.imag() < b.imag(); });
  return v;
}

// The deck of `o` (one frequency, no periodic input) run dense and with --least-damped `count`.
struct DenseAndSparse {
  DeckRun dense, sparse;
};
DenseAndSparse run_both(deckgen::TrainDeckOptions o, int count) {
  TempFolder work("least_damped_train");
  o.nfreq = 1;
  o.periodic = false;
  const auto deck = work.path() / "train.dat";
  { std::ofstream(deck) << deckgen::train_deck(o); }
  const auto dense_dir = work.path() / "dense", sparse_dir = work.path() / "sparse";
  std::filesystem::create_directories(dense_dir);
  std::filesystem::create_directories(sparse_dir);
  return {run_deck(deck.string(), dense_dir, dense_dir, "--no-plots"),
          run_deck(deck.string(), sparse_dir, sparse_dir,
                   "--no-plots --system-method sparse --least-damped " + std::to_string(count))};
}

void expect_rightmost_found(int cars, double coupler) {
  const std::string what = std::to_string(cars) + " cars, coupler " + std::to_string(coupler);
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  o.coupler_stiffness = coupler;
  const auto [dense, sparse] = run_both(o, 10);
  ASSERT_EQ(dense.status, 0) << what << dense.output;
  ASSERT_EQ(sparse.status, 0) << what << sparse.output;
  EXPECT_EQ(sparse.output.find("warning"), std::string::npos) << what << sparse.output;

  std::vector<cd> all, found;
  for (const auto& e : segment3(dense.json).at("eigenvalues")) all.emplace_back(e.at(0).get<double>(), e.at(1).get<double>());
  for (const auto& m : segment3(sparse.json).at("least_damped")) {
    found.emplace_back(m.at("eigenvalue").at(0).get<double>(), m.at("eigenvalue").at(1).get<double>());
    EXPECT_LT(m.at("residual").get<double>(), 1e-10) << what;
  }
  ASSERT_GE(found.size(), 10u) << what;
  all = rightmost_first(all);
  found = rightmost_first(found);
  for (std::size_t k = 0; k < found.size(); ++k) {
    double nearest = 1e300;
    for (const cd& d : all) nearest = std::min(nearest, std::abs(d - found[k]));
    EXPECT_LE(nearest, 1e-8 * std::abs(found[k])) << what << ": mode " << k + 1 << " " << found[k];
    // The k-th rightmost: its real part is the dense k-th largest.
    EXPECT_LE(std::abs(found[k].real() - all[k].real()), 1e-8 * std::abs(all[k])) << what << ": mode " << k + 1;
  }
}

TEST(LeastDampedTrains, FindTheRightmostModesOverLengthsAndCouplers) {
  // Under the sanitizers: the shortest and longest trains at the softest and stiffest couplers.
  const std::vector<int> lengths = kSanitizedBuild ? std::vector<int>{1, 8} : std::vector<int>{1, 3, 8};
  const std::vector<double> couplers = kSanitizedBuild ? std::vector<double>{1e4, 1e7} : std::vector<double>{1e4, 1e5, 1e6, 1e7};
  for (int cars : lengths)
    for (double coupler : couplers) expect_rightmost_found(cars, coupler);
}

// Heavily damped soft couplers make the slowest modes overdamped: a cluster of real eigenvalues,
// one per car, with condition numbers of 1e7-1e8 at 13 cars. The found values must be the
// `count` rightmost dense ones one for one: each matched to its own dense eigenvalue (a real one
// listed as a pair, or found twice from two shifts, has no second partner: the cluster's spacing
// is 1e-3 relative), real ones real, to 1e-5 relative (the dense and sparse solutions of such a
// cluster differ by up to 1e-6 relative from rounding alone).
void expect_overdamped_cluster_found(int cars, double damping, int count) {
  const std::string what = std::to_string(cars) + " cars, coupler damping " + std::to_string(damping) + ", " +
                           std::to_string(count) + " modes";
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  o.coupler_stiffness = 1e3;
  o.coupler_damping = damping;
  const auto [dense, sparse] = run_both(o, count);
  ASSERT_EQ(dense.status, 0) << what << dense.output;
  ASSERT_EQ(sparse.status, 0) << what << sparse.output;
  EXPECT_EQ(sparse.output.find("warning"), std::string::npos) << what << sparse.output;
  std::vector<cd> all, found;
  for (const auto& e : segment3(dense.json).at("eigenvalues")) all.emplace_back(e.at(0).get<double>(), e.at(1).get<double>());
  for (const auto& m : segment3(sparse.json).at("least_damped"))
    found.emplace_back(m.at("eigenvalue").at(0).get<double>(), m.at("eigenvalue").at(1).get<double>());
  all = rightmost_first(all);
  found = rightmost_first(found);
  ASSERT_GE(found.size(), static_cast<std::size_t>(count)) << what;
  ASSERT_LE(found.size(), static_cast<std::size_t>(count + 1)) << what;
  ASSERT_EQ(all.at(0).imag(), 0.0) << what << ": the rightmost dense mode is not the overdamped cluster";
  std::vector<bool> taken(all.size(), false);
  for (std::size_t k = 0; k < found.size(); ++k) {
    std::size_t best = all.size();
    for (std::size_t j = 0; j < all.size(); ++j)
      if (!taken[j] && (best == all.size() || std::abs(all[j] - found[k]) < std::abs(all[best] - found[k]))) best = j;
    ASSERT_LT(best, all.size()) << what;
    taken[best] = true;
    EXPECT_LE(std::abs(all[best] - found[k]), 1e-5 * std::abs(all[best])) << what << ": mode " << k + 1 << " " << found[k];
    EXPECT_EQ(found[k].imag() == 0, all[best].imag() == 0) << what << ": mode " << k + 1 << " " << found[k];
    EXPECT_LT(best, found.size()) << what << ": mode " << k + 1 << " is not among the rightmost";
  }
}

TEST(LeastDampedTrains, FindOverdampedClustersOfHeavilyDampedCouplersOnceEach) {
  expect_overdamped_cluster_found(8, 3e5, 20);
  expect_overdamped_cluster_found(8, 1e6, 20);
  if (!kSanitizedBuild) expect_overdamped_cluster_found(13, 1e6, 10);  // the 8-car runs check the same code there
}

TEST(LeastDampedTrains, TwentyFiveCarsWithSoftCouplersAgreeWithTheDenseSolution) {
  if (kSanitizedBuild) GTEST_SKIP() << "too slow under the sanitizers; the 1- and 8-car cases and the ten-car sparse-path tests run the same code there";
  expect_rightmost_found(25, 1e5);
}

}  // namespace
}  // namespace dynalist::testing
