#include "core/util/Worker.h"

#include <cassert>
#include <utility>

namespace oe {

Worker::Worker() : thread_([this] { loop(); }) {}

Worker::~Worker() {
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return !running_; });
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void Worker::submit(std::function<void()> job) {
  assert(!pending_);
  {
    std::lock_guard lock(mutex_);
    job_ = std::move(job);
    running_ = true;
    finished_ = false;
  }
  pending_ = true;
  wake_.notify_one();
}

bool Worker::finished() const {
  std::lock_guard lock(mutex_);
  return finished_;
}

void Worker::wait() {
  if (!pending_) return;
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return finished_; });
  pending_ = false;
  if (std::exception_ptr e = std::exchange(failure_, nullptr)) std::rethrow_exception(e);
}

void Worker::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || (running_ && job_); });
    if (stop_) return;
    std::function<void()> job = std::move(job_);
    job_ = nullptr;
    lock.unlock();
    std::exception_ptr failure;
    try {
      job();
    } catch (...) {
      failure = std::current_exception();  // for wait() to throw on the caller's thread
    }
    lock.lock();
    failure_ = failure;
    running_ = false;
    finished_ = true;
    done_.notify_all();
  }
}

}  // namespace oe
