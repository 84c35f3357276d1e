#include "bake/core/progress.h"

#include <fmt/format.h>

namespace dusk {

ProgressMode progressModeFor(std::string_view option, bool quiet, bool stderr_is_tty) {
  if (quiet || option == "never") return ProgressMode::kOff;
  if (option == "always") return ProgressMode::kLive;
  return stderr_is_tty ? ProgressMode::kLive : ProgressMode::kLines;
}

Progress::Progress(ProgressMode mode, size_t total, std::FILE* out) : mode_(mode), total_(total), out_(out) {}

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
  if (mode_ == ProgressMode::kLive) draw(fmt::format("[{}/{}] {} ...", done_, total_, item));
}

void Progress::finished(std::string_view item, std::string_view status) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (mode_ == ProgressMode::kLive) {
    draw(fmt::format("[{}/{}] {} {}", done_, total_, item, status));
  } else if (mode_ == ProgressMode::kLines) {
    std::fputs(fmt::format("[{}/{}] {} {}\n", done_, total_, item, status).c_str(), out_);
    std::fflush(out_);
  }
}

}  // namespace dusk
