// Progress reporting on stderr for multi-item jobs (the assets of a bake, the frames of a render).
//
// kLive redraws one line in place ("[3/7] baked clouds (1.2 s)"), for a terminal; kLines prints one
// line per finished item, for logs and CI, and a line for a started item (a frame's sample) when
// nothing was printed for `line_interval` seconds, so that a long item still shows it is alive at
// a bounded rate; kOff prints nothing. Mode "auto" picks kLive when stderr is a TTY and kLines
// otherwise. Thread-safe.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>

namespace dusk {

enum class ProgressMode { kOff, kLines, kLive };

// Maps the --progress value ("auto", "always", "never") to a mode; `quiet` forces kOff.
ProgressMode progressModeFor(std::string_view option, bool quiet, bool stderr_is_tty);

class Progress {
 public:
  Progress(ProgressMode mode, size_t total, std::FILE* out = stderr, double line_interval = 10.0);
  ~Progress();  // ends a live line
  void started(std::string_view item);
  void finished(std::string_view item, std::string_view status);

 private:
  void draw(std::string_view text);
  ProgressMode mode_;
  size_t total_;
  size_t done_ = 0;
  std::FILE* out_;
  double line_interval_;
  std::chrono::steady_clock::time_point last_line_;
  std::mutex mutex_;
  bool live_line_open_ = false;
};

// "512 B", "1.2 KiB", "3.4 MiB"; "12.0 ms", "1.23 s", "2m05s".
std::string formatBytes(uint64_t bytes);
std::string formatSeconds(double seconds);

}  // namespace dusk
