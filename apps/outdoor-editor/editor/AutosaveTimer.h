#pragma once
// When the autosave copy is due: every interval seconds while there are edits not yet in a copy.
// The time comes from the caller, so that tests can step it.
#include <chrono>

namespace oe::editor {

class AutosaveTimer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit AutosaveTimer(Clock::time_point start) : last_(start) {}

  void edited() { edited_ = true; }
  // True when a copy should be written now (the interval counts from here again); intervalSeconds
  // <= 0 turns autosave off, and a document without unsaved changes needs no copy.
  bool due(Clock::time_point now, int intervalSeconds, bool modified);
  // The copy was written: nothing to save until the next edit.
  void saved() { edited_ = false; }

 private:
  Clock::time_point last_;
  bool edited_ = false;
};

}  // namespace oe::editor
