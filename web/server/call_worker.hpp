#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

// The thread that runs API calls, in arrival order, so that a call waiting for the loop (a
// step, a deployment being built) never holds the server's network thread: streams and
// /health go on meanwhile.

namespace sot::web {

class CallWorker {
 public:
  explicit CallWorker(std::size_t capacity) : capacity_(capacity) {}
  CallWorker(const CallWorker&) = delete;
  CallWorker& operator=(const CallWorker&) = delete;
  ~CallWorker() { stop(Queued::Drop); }

  /// What stop() does with the calls still queued.
  enum class Queued { Run, Drop };

  void start() {
    thread_ = std::thread([this] { run(); });
  }

  /// Queues a call; false when `capacity` calls are waiting already.
  bool post(std::function<void()> call) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_ || calls_.size() >= capacity_) return false;
      calls_.push_back(std::move(call));
    }
    ready_.notify_one();
    return true;
  }

  /// Runs or drops what is queued (a dropped call is destroyed unrun), then joins.
  void stop(Queued queued) {
    std::deque<std::function<void()>> dropped;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
      if (queued == Queued::Drop) dropped.swap(calls_);
    }
    ready_.notify_one();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ready_.wait(lock, [this] { return stopping_ || !calls_.empty(); });
      if (calls_.empty()) return;
      std::function<void()> call = std::move(calls_.front());
      calls_.pop_front();
      lock.unlock();
      try {
        call();
      } catch (...) {
        // A call reports its own errors; what escapes (out of memory) must not end the thread.
      }
      call = nullptr;  // what it holds is released here, on this thread
      lock.lock();
    }
  }

  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> calls_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace sot::web
