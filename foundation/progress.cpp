#include "dusk/progress.h"

#include <fmt/format.h>

namespace dusk {

ProgressMode progressModeFor(std::string_view option, bool quiet, bool stderr_is_tty) {
  if (quiet || option == "never") return ProgressMode::kOff;
  if (option == "always") return ProgressMode::kLive;
  return stderr_is_tty ? ProgressMode::kLive : ProgressMode::kLines;
}

Progress::Progress(ProgressMode mode, size_t total, std::FILE* out, double line_interval)
    : mode_(mode), total_(total), out_(out), line_interval_(line_interval), last_line_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (live_line_open_) {
    std::fputs("\r\x1b[K", out_);
    std::fflush(out_);
  }
}

void Progress::draw(std::string_view text) {
  std::fputs(fmt::format("\r\x1b[K{}", text).c_str(), out_);
  std::fflush(out_);
  live_line_open_ = true;
}

void Progress::started(std::string_view item) {
  std::lock_guard lock(mutex_);
  if (mode_ == ProgressMode::kLive) {
    draw(fmt::format("[{}/{}] {} ...", done_, total_, item));
  } else if (mode_ == ProgressMode::kLines &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() - last_line_).count() >= line_interval_) {
    std::fputs(fmt::format("[{}/{}] {} ...\n", done_, total_, item).c_str(), out_);
    std::fflush(out_);
    last_line_ = std::chrono::steady_clock::now();
  }
}

void Progress::finished(std::string_view item, std::string_view status) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (mode_ == ProgressMode::kLive) {
    draw(fmt::format("[{}/{}] {} {}", done_, total_, item, status));
  } else if (mode_ == ProgressMode::kLines) {
    std::fputs(fmt::format("[{}/{}] {} {}\n", done_, total_, item, status).c_str(), out_);
    std::fflush(out_);
    last_line_ = std::chrono::steady_clock::now();
  }
}

std::string formatBytes(uint64_t bytes) {
  if (bytes < 1024) return fmt::format("{} B", bytes);
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 3) {
    value /= 1024.0;
    ++unit;
  }
  return fmt::format("{:.1f} {}", value, units[unit]);
}

std::string formatSeconds(double seconds) {
  if (seconds < 1.0) return fmt::format("{:.1f} ms", seconds * 1000.0);
  if (seconds < 120.0) return fmt::format("{:.2f} s", seconds);
  return fmt::format("{}m{:02d}s", static_cast<int>(seconds) / 60, static_cast<int>(seconds) % 60);
}

}  // namespace dusk
