#pragma once
// Progress of a long stage: a redrawn bar with rate and ETA on a terminal, periodic log lines
// otherwise. advance() is thread-safe and cheap (one atomic add); a background thread renders.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace robotour {

enum class ProgressMode { automatic, always, never };
ProgressMode parse_progress_mode(const std::string& s);  // "auto" | "always" | "never"

class Progress {
 public:
  Progress(std::string label, std::size_t total, ProgressMode mode);
  ~Progress();  // finish() if not yet called
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::size_t n = 1) { done_.fetch_add(n, std::memory_order_relaxed); }
  void finish();

 private:
  void render(bool final_line);
  void loop();

  std::string label_;
  std::size_t total_;
  bool bar_;      // redraw a bar on a terminal
  bool enabled_;  // anything at all (log lines when not a bar)
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_log_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace robotour
