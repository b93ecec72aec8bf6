// Wall time spent in each stage of a run (parse, Segment 1, synthesis, eigen, blocks, M.D.F.,
// Segment 4, listing, JSON), printed to standard error at the end of the run when the
// environment variable DYNALIST_TIMINGS is set (docs/performance.md). The CLI's own
// bookkeeping: library code does not time itself.
#pragma once
#include <chrono>
#include <ctime>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::cli {

class StageTimes {
 public:
  // Adds the time from construction to destruction to `stage`.
  class Scope {
   public:
    Scope(StageTimes& times, std::string_view stage) : times_(times), stage_(stage) {}
    ~Scope() {
      times_.add(stage_, std::chrono::duration<double>(Clock::now() - start_).count(),
                 static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC);
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StageTimes& times_;
    std::string stage_;
    std::chrono::steady_clock::time_point start_ = Clock::now();
    std::clock_t cpu_start_ = std::clock();
  };

  // Wall time and the process's CPU time (all threads) spent in the stage.
  void add(std::string_view stage, double seconds, double cpu_seconds);
  void clear() { stages_.clear(); }
  // "timing: STAGE WALL s wall CPU s cpu" lines in first-use order, then the sum; empty when
  // nothing ran.
  std::string report() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Stage {
    std::string name;
    double wall = 0, cpu = 0;
  };
  std::vector<Stage> stages_;
};

// The run's stage times (one run at a time per process, as the CLI runs).
StageTimes& stage_times();
// DYNALIST_TIMINGS is set and not "0".
bool stage_times_wanted();

}  // namespace dynalist::cli
