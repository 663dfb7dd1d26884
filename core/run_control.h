// How a long run is steered from outside, whatever it computes (a sweep, a
// fuzz run, a mission, a table): a flag that asks it to stop (it then ends
// cleanly with what it computed), where its progress lines go, and how many
// worker threads it may use, within the one limit every run shares.
#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace lblcheck {

// The most worker threads any run takes: far above any machine it runs on,
// low enough that a mistyped count fails instead of starting a thousand
// idle threads.
inline constexpr int kMaxThreads = 1024;

struct RunControl {
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by Ctrl-C): finish cleanly, soon
  std::function<void(const std::string& line)> on_progress;  // a line for the user; may be empty
  int threads = 0;  // 0: one per hardware thread; else 1 .. kMaxThreads

  bool stop_requested() const { return stop != nullptr && stop->load(); }
  void progress(const std::string& line) const {
    if (on_progress) on_progress(line);
  }
  // `threads`, or the hardware's thread count (at least 1) for 0.
  int thread_count() const;
};

}  // namespace lblcheck
