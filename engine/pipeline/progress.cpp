#include "engine/pipeline/progress.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace robotour {

ProgressMode parse_progress_mode(const std::string& s) {
  if (s == "auto") return ProgressMode::automatic;
  if (s == "always") return ProgressMode::always;
  if (s == "never") return ProgressMode::never;
  throw std::invalid_argument("--progress must be auto, always or never, not '" + s + "'");
}

Progress::Progress(std::string label, std::size_t total, ProgressMode mode)
    : label_(std::move(label)), total_(total), start_(std::chrono::steady_clock::now()), last_log_(start_) {
  const bool tty = isatty(STDERR_FILENO) != 0;
  bar_ = (mode == ProgressMode::always) || (mode == ProgressMode::automatic && tty);
  enabled_ = mode != ProgressMode::never && total_ > 0;
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() { finish(); }

void Progress::finish() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  render(true);
}

void Progress::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(bar_ ? 200 : 1000));
    if (!stop_) render(false);
  }
}

void Progress::render(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::size_t done = std::min(done_.load(), total_);
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : NAN;
  const double frac = total_ ? static_cast<double>(done) / total_ : 1.0;
  if (bar_) {
    constexpr int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar.resize(width, '-');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %5.1f%%  %.0f/s  ETA %s   ", label_.c_str(), bar.c_str(), done,
                 total_, 100 * frac, rate, std::isnan(eta) ? "--" : (std::to_string(static_cast<int>(eta)) + " s").c_str());
    if (final_line) std::fputc('\n', stderr);
    std::fflush(stderr);
  } else if (final_line || now - last_log_ >= std::chrono::seconds(5)) {
    last_log_ = now;
    spdlog::info("{}: {}/{} ({:.1f}%), {:.0f}/s, elapsed {:.1f} s{}", label_, done, total_, 100 * frac, rate, elapsed,
                 std::isnan(eta) || final_line ? std::string() : fmt::format(", ETA {:.0f} s", eta));
  }
}

}  // namespace robotour
