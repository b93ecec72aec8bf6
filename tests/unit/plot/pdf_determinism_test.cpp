// The same plots give a byte-identical PDF whenever they are drawn: cairo's /CreationDate (the
// only time stamp it writes) is fixed by the sink.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "unit/plot/oscillator.hpp"

namespace dynalist::plot {
namespace {

TEST(PdfDeterminism, SamePlotsSecondsApartGiveIdenticalBytes) {
  const std::string first = testing::oscillator_pdf("DETERMINISM", "pdf_determinism_a");
  // The creation date has one-second resolution: without the fixed date the two would differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const std::string second = testing::oscillator_pdf("DETERMINISM", "pdf_determinism_b");
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.substr(0, 5), "%PDF-");
  EXPECT_TRUE(first == second) << "PDF bytes differ between two runs";
  EXPECT_NE(first.find("/CreationDate (19760101000000Z)"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::plot
