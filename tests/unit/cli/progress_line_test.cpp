#include "dynalist/cli/progress_line.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace dynalist::cli {
namespace {

using namespace std::chrono_literals;

struct FakeClock {
  std::chrono::steady_clock::time_point now{};
  ProgressLine::Clock fn() {
    return [this] { return now; };
  }
};

TEST(ProgressLine, ShortWorkDrawsNothing) {
  std::ostringstream out;
  FakeClock clock;
  {
    ProgressLine p(out, false, clock.fn());
    p.stage("Segment 1, case 1");
    clock.now += 500ms;
    p.step("frequency", 10, 10);
  }
  EXPECT_EQ(out.str(), "");
}

TEST(ProgressLine, PlainLinesAreOccasionalAndNameTheWork) {
  std::ostringstream out;
  FakeClock clock;
  ProgressLine p(out, false, clock.fn(), 5s);
  p.stage("Segment 4, case 5");
  clock.now += 2s;
  p.step("frequency", 1, 100);  // first line after the silent second
  for (long k = 2; k < 100; ++k) {
    clock.now += 100ms;  // 9.8 s in all: one more line at 5 s
    p.step("frequency", k, 100);
  }
  p.step("frequency", 100, 100);  // the last item is always shown
  std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 3) << s;
  EXPECT_NE(s.find("dynalist: Segment 4, case 5: frequency 1 of 100\n"), std::string::npos) << s;
  EXPECT_NE(s.find("frequency 100 of 100\n"), std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
}

TEST(ProgressLine, TerminalLineIsRedrawnInPlaceWithTimeLeftAndClearedAtTheEnd) {
  std::ostringstream out;
  FakeClock clock;
  {
    ProgressLine p(out, true, clock.fn());
    clock.now += 2s;
    p.step("sweep speed", 0, 40);
    clock.now += 10s;
    p.step("sweep speed", 10, 40, "bracket 600-650");
  }
  std::string s = out.str();
  EXPECT_NE(s.find("\r\x1b[Ksweep speed 10 of 40 (bracket 600-650), about 30 s left"), std::string::npos) << s;
  EXPECT_EQ(s.substr(s.size() - 4), "\r\x1b[K");
  EXPECT_EQ(s.find('\n'), std::string::npos);
}

TEST(ProgressLine, SilentStartIsAdjustable) {
  std::ostringstream out;
  FakeClock clock;
  ProgressLine p(out, false, clock.fn(), 5s, 0ms);
  p.stage("Segment 1, case 1");  // at once: no silent start
  EXPECT_EQ(out.str(), "dynalist: Segment 1, case 1\n");
  std::ostringstream later;
  ProgressLine q(later, false, clock.fn(), 5s, 3s);
  clock.now += 2s;
  q.stage("Segment 3, case 2");
  EXPECT_EQ(later.str(), "");
  clock.now += 2s;
  q.step("frequency", 5, 5);
  EXPECT_EQ(later.str(), "dynalist: Segment 3, case 2: frequency 5 of 5\n");
}

TEST(ProgressLine, DelaySettingIsSecondsOrElseOneSecond) {
  EXPECT_EQ(progress_delay(nullptr), 1000ms);
  EXPECT_EQ(progress_delay(""), 1000ms);
  EXPECT_EQ(progress_delay("0"), 0ms);
  EXPECT_EQ(progress_delay("2.5"), 2500ms);
  EXPECT_EQ(progress_delay("-1"), 1000ms);
  EXPECT_EQ(progress_delay("soon"), 1000ms);
  EXPECT_EQ(progress_delay("3s"), 1000ms);
}

TEST(ProgressLine, QuietIsSilentAndOtherwiseALineOnStandardError) {
  EXPECT_NE(dynamic_cast<core::SilentProgress*>(make_stderr_progress(true).get()), nullptr);
  EXPECT_NE(dynamic_cast<ProgressLine*>(make_stderr_progress(false).get()), nullptr);
}

}  // namespace
}  // namespace dynalist::cli
