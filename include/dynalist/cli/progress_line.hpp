// Progress drawn on standard error: one updating line on a terminal, occasional plain lines
// otherwise (a log file, CI). Nothing is drawn during the first second, so short runs stay silent.
// The environment variable DYNALIST_PROGRESS_DELAY (seconds, e.g. 0) changes that first second.
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>

#include "dynalist/core/progress.hpp"

namespace dynalist::cli {

class ProgressLine final : public core::Progress {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  // terminal: redraw one line in place ("\r...\x1b[K"); otherwise write whole lines, at most one
  // every plain_interval. Nothing is drawn before silent_start has passed. clock is injectable
  // for tests.
  ProgressLine(std::ostream& out, bool terminal, Clock clock = std::chrono::steady_clock::now,
               std::chrono::milliseconds plain_interval = std::chrono::seconds(5),
               std::chrono::milliseconds silent_start = std::chrono::seconds(1));
  ~ProgressLine() override;  // a terminal line is cleared, so what follows starts at column 1
  void stage(std::string_view text) override;
  void step(std::string_view what, long done, long total, std::string_view detail = {}) override;

 private:
  void show(bool force);
  std::ostream& out_;
  bool terminal_;
  Clock clock_;
  std::chrono::milliseconds plain_interval_;
  std::chrono::milliseconds silent_start_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_drawn_, what_start_;
  std::string stage_, what_, text_, drawn_;
  bool line_open_ = false;
  bool ever_drawn_ = false;
};

// The silent start a DYNALIST_PROGRESS_DELAY setting asks for: that many seconds when it is a
// number from 0 to 1e6, otherwise (unset, empty, not a number) one second.
std::chrono::milliseconds progress_delay(const char* setting);

// The progress of a command-line run: a ProgressLine on standard error (a terminal line when
// stderr is a terminal) silent for progress_delay(DYNALIST_PROGRESS_DELAY), or nothing when quiet.
std::unique_ptr<core::Progress> make_stderr_progress(bool quiet);

}  // namespace dynalist::cli
