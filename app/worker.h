#pragma once
// One thread that runs tasks one at a time, in the order they were handed over, each to its end.
// The document's events are applied on it so that the drawing thread never waits for long work
// (document_controller.h); a thread that lives as long as the document keeps its thread-local
// caches (the distance fields' accessors) from one event to the next.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

namespace skein::app {

class Worker {
 public:
  Worker();
  // Runs the tasks already handed over, then stops the thread.
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Queues `task` after those handed over before it; the future becomes ready when it has run
  // and holds what it threw.
  std::future<void> run(std::function<void()> task);

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> tasks_;
  bool stopping_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace skein::app
