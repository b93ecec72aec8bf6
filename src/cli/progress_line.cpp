#include "dynalist/cli/progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace dynalist::cli {
namespace {

using std::chrono::duration_cast;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr milliseconds kTerminalRedraw{100};  // at most ten redraws a second

std::string time_left(std::chrono::steady_clock::duration elapsed, long done, long total) {
  if (done <= 0 || done >= total || elapsed < seconds(1)) return {};
  double left = static_cast<double>(duration_cast<milliseconds>(elapsed).count()) / 1000.0 * static_cast<double>(total - done) /
                static_cast<double>(done);
  long s = static_cast<long>(left + 0.5);
  std::ostringstream o;
  o << ", about ";
  if (s >= 3600)
    o << s / 3600 << " h " << (s % 3600) / 60 << " min";
  else if (s >= 60)
    o << s / 60 << " min " << s % 60 << " s";
  else
    o << s << " s";
  o << " left";
  return o.str();
}

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, bool terminal, Clock clock, milliseconds plain_interval,
                           milliseconds silent_start)
    : out_(out), terminal_(terminal), clock_(std::move(clock)), plain_interval_(plain_interval),
      silent_start_(silent_start) {
  start_ = clock_();
  last_drawn_ = start_;
  what_start_ = start_;
}

ProgressLine::~ProgressLine() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && line_open_) out_ << "\r\x1b[K" << std::flush;
}

void ProgressLine::stage(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  stage_ = text;
  what_.clear();
  text_ = stage_;
  show(false);
}

void ProgressLine::step(std::string_view what, long done, long total, std::string_view detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto now = clock_();
  if (what != what_ || done <= 0) {
    what_ = what;
    what_start_ = now;
  }
  std::ostringstream o;
  if (!stage_.empty()) o << stage_ << ": ";
  o << what << ' ' << done << " of " << total;
  if (!detail.empty()) o << " (" << detail << ')';
  o << time_left(now - what_start_, done, total);
  text_ = o.str();
  show(done >= total);
}

// Called with the mutex held. force: the last item of a piece of work (always worth a plain line
// once the silent start is over).
void ProgressLine::show(bool force) {
  auto now = clock_();
  if (now - start_ < silent_start_ || text_ == drawn_) return;
  if (terminal_) {
    if (ever_drawn_ && !force && now - last_drawn_ < kTerminalRedraw) return;
    out_ << "\r\x1b[K" << text_ << std::flush;
    line_open_ = true;
  } else {
    if (ever_drawn_ && !force && now - last_drawn_ < plain_interval_) return;
    out_ << "dynalist: " << text_ << '\n' << std::flush;
  }
  drawn_ = text_;
  last_drawn_ = now;
  ever_drawn_ = true;
}

milliseconds progress_delay(const char* setting) {
  constexpr milliseconds kSilentStart{1000};  // short runs draw nothing
  if (!setting || !*setting) return kSilentStart;
  char* end = nullptr;
  const double s = std::strtod(setting, &end);
  if (*end != '\0' || !std::isfinite(s) || s < 0 || s > 1e6) return kSilentStart;
  return milliseconds(static_cast<long long>(s * 1000.0 + 0.5));
}

std::unique_ptr<core::Progress> make_stderr_progress(bool quiet) {
  if (quiet) return std::make_unique<core::SilentProgress>();
  return std::make_unique<ProgressLine>(std::cerr, isatty(STDERR_FILENO) == 1, std::chrono::steady_clock::now,
                                        seconds(5), progress_delay(std::getenv("DYNALIST_PROGRESS_DELAY")));
}

}  // namespace dynalist::cli
