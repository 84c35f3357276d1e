#include "dusk/gl/pass_clock.h"

#include <algorithm>

namespace dusk::gl {

double FrameTiming::cpuMs() const {
  double passes_ms = 0;
  for (const auto& [name, t] : passes) passes_ms += t.wall_ms;
  return std::max(0.0, total_ms - passes_ms - readback_ms);
}

PassTiming& FrameTiming::pass(const std::string& name) {
  for (auto& [n, t] : passes) {
    if (n == name) return t;
  }
  return passes.emplace_back(name, PassTiming{}).second;
}

FrameTiming& FrameTiming::operator+=(const FrameTiming& o) {
  for (const auto& [name, t] : o.passes) {
    PassTiming& mine = pass(name);
    mine.gl_ms += t.gl_ms;
    mine.wall_ms += t.wall_ms;
  }
  readback_ms += o.readback_ms;
  total_ms += o.total_ms;
  return *this;
}

}  // namespace dusk::gl
