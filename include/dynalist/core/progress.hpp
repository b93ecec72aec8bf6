// Progress of long work (segments, frequency loops, sweeps, studies): library code reports through
// this interface and never prints; the command line decides how it is drawn
// (cli::make_stderr_progress) or that it is not drawn at all.
#pragma once
#include <string_view>

namespace dynalist::core {

// Implementations must be safe to call from several threads at once (parallel sweep points).
class Progress {
 public:
  virtual ~Progress() = default;
  // A new stage of the run, such as "Segment 3, case 4".
  virtual void stage(std::string_view text) = 0;
  // Item `done` of `total` of the work named `what` ("sweep speed", "frequency"), with an optional
  // detail ("bracket 600-650").
  virtual void step(std::string_view what, long done, long total, std::string_view detail = {}) = 0;
};

// A Progress that draws nothing (--quiet).
class SilentProgress final : public Progress {
 public:
  void stage(std::string_view) override {}
  void step(std::string_view, long, long, std::string_view) override {}
};

// A shared SilentProgress: the default for every library call.
Progress& no_progress();

}  // namespace dynalist::core
