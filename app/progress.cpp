#include "progress.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace solidray {

ProgressBar::ProgressBar(std::atomic<std::int64_t>& done, std::int64_t total)
    : done_(done), total_(total), start_(std::chrono::steady_clock::now()) {
  thread_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stopping_; })) draw();
  });
}

ProgressBar::~ProgressBar() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
}

void ProgressBar::draw() const {
  const double fraction = total_ > 0 ? static_cast<double>(done_.load()) / total_ : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(filled, '#');
  bar.resize(width, '.');
  std::string remaining = "--";
  if (fraction > 0.01) remaining = fmt::format("{:.1f}s", elapsed * (1 - fraction) / fraction);
  fmt::print(stderr, "\r[{}] {:3.0f}%  elapsed {:.1f}s  remaining {}\033[K", bar, 100 * fraction, elapsed, remaining);
  std::fflush(stderr);
}

}  // namespace solidray
