#include "editor/TaskRunner.h"

#include <cstdio>

namespace oe::editor {

bool TaskRunner::refuse() {
  if (!task_) return false;
  status_ = "busy: " + task_->title() + " (wait for it to finish)";
  return true;
}

bool TaskRunner::start(std::string title, BackgroundTask::Work work, bool cancellable) {
  if (refuse()) return false;
  frames_ = 0;
  task_ = std::make_unique<BackgroundTask>(std::move(title), std::move(work), cancellable);
  return true;
}

void TaskRunner::cancel() {
  if (task_) task_->cancel();
}

bool TaskRunner::poll() {
  if (!task_) return false;
  if (!task_->done()) {
    ++frames_;
    return false;
  }
  std::unique_ptr<BackgroundTask> t = std::move(task_);
  t->finish([&](const std::string& e) { status_ = e; });
  char head[96];
  std::snprintf(head, sizeof head, "\" finished in %.2f s, %d frames drawn meanwhile: ", t->seconds(),
                frames_);
  log_("task \"" + t->title() + head + status_);
  return true;
}

}  // namespace oe::editor
