// GroupValues::sparse_matrix holds exactly what matrix() gives (Sample Problem 1's G and PHI),
// clipped to the requested size, with no stored zeros.
#include <gtest/gtest.h>

#include "dynalist/deck/deck.hpp"

namespace dynalist::deck {
namespace {

TEST(GroupValuesSparse, EqualsTheDenseMatrixOfTheSameSize) {
  Diagnostics diags;
  const Deck d = read_deck(std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat", diags);
  const GroupValues& syn = *d.cases.at(2).group;
  const SpMat g = syn.sparse_matrix("G", 4, 23);
  EXPECT_EQ(Mat(g), syn.matrix("G", 4, 23));
  EXPECT_EQ(g.nonZeros(), 8);
  EXPECT_TRUE(g.isCompressed());
  // Clipped like matrix(): a smaller request drops the elements outside it.
  EXPECT_EQ(Mat(syn.sparse_matrix("G", 2, 12)), syn.matrix("G", 2, 12));
  EXPECT_EQ(syn.sparse_matrix("G", 2, 12).nonZeros(), 3);
  const GroupValues& car = *d.cases.at(0).group;
  EXPECT_EQ(Mat(car.sparse_matrix("PHI", 7, 4)), car.matrix("PHI", 7, 4));
  EXPECT_EQ(syn.sparse_matrix("G", 0, 23).rows(), 0);
}

}  // namespace
}  // namespace dynalist::deck
