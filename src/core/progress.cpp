#include "dynalist/core/progress.hpp"

namespace dynalist::core {

Progress& no_progress() {
  static SilentProgress none;
  return none;
}

}  // namespace dynalist::core
