// Stage times: a stage met twice is summed, stages keep their first-use order, the sum closes.
#include "dynalist/cli/stage_times.hpp"

#include <gtest/gtest.h>

namespace dynalist::cli {
namespace {

TEST(StageTimes, SumsRepeatedStagesInFirstUseOrder) {
  StageTimes t;
  EXPECT_EQ(t.report(), "");
  t.add("parse", 0.5, 0.25);
  t.add("eigen", 2.0, 1.0);
  t.add("parse", 0.25, 0.25);
  EXPECT_EQ(t.report(),
            "timing: parse         0.7500 s wall    0.5000 s cpu\n"
            "timing: eigen         2.0000 s wall    1.0000 s cpu\n"
            "timing: stages        2.7500 s wall    1.5000 s cpu\n");
  { const StageTimes::Scope s(t, "listing"); }
  EXPECT_NE(t.report().find("timing: listing"), std::string::npos);
  t.clear();
  EXPECT_EQ(t.report(), "");
}

}  // namespace
}  // namespace dynalist::cli
