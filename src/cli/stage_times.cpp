// Stage times of a run (include/dynalist/cli/stage_times.hpp).
#include "dynalist/cli/stage_times.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace dynalist::cli {

void StageTimes::add(std::string_view stage, double seconds, double cpu_seconds) {
  for (Stage& s : stages_)
    if (s.name == stage) {
      s.wall += seconds;
      s.cpu += cpu_seconds;
      return;
    }
  stages_.push_back({std::string(stage), seconds, cpu_seconds});
}

std::string StageTimes::report() const {
  std::string out;
  double wall = 0, cpu = 0;
  char line[128];
  for (const Stage& s : stages_) {
    std::snprintf(line, sizeof line, "timing: %-10s %9.4f s wall %9.4f s cpu\n", s.name.c_str(), s.wall, s.cpu);
    out += line;
    wall += s.wall;
    cpu += s.cpu;
  }
  if (!stages_.empty()) {
    std::snprintf(line, sizeof line, "timing: %-10s %9.4f s wall %9.4f s cpu\n", "stages", wall, cpu);
    out += line;
  }
  return out;
}

StageTimes& stage_times() {
  static StageTimes times;
  return times;
}

bool stage_times_wanted() {
  const char* v = std::getenv("DYNALIST_TIMINGS");
  return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

}  // namespace dynalist::cli
