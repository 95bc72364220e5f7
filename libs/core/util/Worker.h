#pragma once
// One thread kept for jobs run one at a time beside the caller (the levels of detail's background
// batches). A thread made per job would cost a start each time and, with glibc, spread the
// meshes it allocates over new malloc arenas that freeing on the caller's thread does not give
// back; this one lives as long as its owner.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace oe {

class Worker {
 public:
  Worker();
  ~Worker();  // waits for the job running, then ends the thread
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Starts job on the thread. Requires !pending().
  void submit(std::function<void()> job);
  // A job submitted and not yet taken by wait().
  bool pending() const { return pending_; }
  // The submitted job has finished (wait() then returns at once).
  bool finished() const;
  // Waits for the submitted job to finish and takes it: pending() is false after. What the job
  // threw is thrown here.
  void wait();

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::function<void()> job_;
  std::exception_ptr failure_;
  bool running_ = false, finished_ = false, stop_ = false;
  bool pending_ = false;  // the caller's side: submitted, not waited for
  std::thread thread_;
};

}  // namespace oe
