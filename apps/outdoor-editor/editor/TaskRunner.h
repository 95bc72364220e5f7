#pragma once
// At most one long operation at a time. While it runs the scene must not change, so edits and
// other operations are refused with a status line that says why (the camera still moves).
#include <memory>
#include <string>

#include "editor/BackgroundTask.h"
#include "editor/LogLine.h"

namespace oe::editor {

class TaskRunner {
 public:
  TaskRunner(std::string& status, LogLine log) : status_(status), log_(std::move(log)) {}

  bool busy() const { return task_ != nullptr; }
  const BackgroundTask* current() const { return task_.get(); }
  // True (and the status says so) while a task runs.
  bool refuse();
  // Starts `work` on a worker thread unless one runs already; returns whether it started.
  bool start(std::string title, BackgroundTask::Work work, bool cancellable);
  void cancel();
  // Call every frame: counts the frame, or takes a finished task's result on this thread and logs
  // it. Returns true when a task finished.
  bool poll();
  // Waits for a task still running and drops it (the window is closing).
  void stop() { task_.reset(); }

 private:
  std::string& status_;
  LogLine log_;
  std::unique_ptr<BackgroundTask> task_;
  int frames_ = 0;  // frames drawn while it ran
};

}  // namespace oe::editor
