#include "editor/AutosaveTimer.h"

namespace oe::editor {

bool AutosaveTimer::due(Clock::time_point now, int intervalSeconds, bool modified) {
  if (intervalSeconds <= 0 || !edited_ || !modified) return false;
  if (std::chrono::duration<double>(now - last_).count() < intervalSeconds) return false;
  last_ = now;
  return true;
}

}  // namespace oe::editor
