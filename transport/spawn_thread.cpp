#include "transport/internal/spawn_thread.h"

#include <condition_variable>
#include <deque>
#include <future>
#include <mutex>
#include <thread>

namespace lblcheck {
namespace {

class SpawnThread {
 public:
  SpawnThread() {
    std::thread([this] { loop(); }).detach();
  }
  void run(const std::function<void()>& task) {
    std::packaged_task<void()> job(task);
    std::future<void> done = job.get_future();
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    wake_.notify_one();
    done.get();  // rethrows what the task threw
  }

 private:
  void loop() {
    for (;;) {
      std::packaged_task<void()> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return !jobs_.empty(); });
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
};

}  // namespace

void run_on_spawn_thread(const std::function<void()>& task) {
  // Never destroyed: the detached thread uses it until the process ends.
  static SpawnThread* const spawner = new SpawnThread();
  spawner->run(task);
}

}  // namespace lblcheck
