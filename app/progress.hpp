#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

namespace solidray {

// A progress bar on stderr (percent, elapsed, remaining), redrawn a few times a second by
// its own thread from an atomic pixel counter the render threads advance. Only used when
// stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar(std::atomic<std::int64_t>& done, std::int64_t total);
  ~ProgressBar();  // stops the thread and clears the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  void draw() const;

  std::atomic<std::int64_t>& done_;
  std::int64_t total_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace solidray
