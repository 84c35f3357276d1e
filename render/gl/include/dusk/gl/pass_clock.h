// GPU pass timing: where a frame's time went, pass by pass, on both clocks.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "dusk/check.h"
#include "dusk/gl/gl_api.h"

namespace dusk::gl {

// Where a frame's time went, summed over its samples (milliseconds). Each pass has two times: `gl`
// from GL timestamp queries around it, and `wall` on the CPU's clock from its first GL call until
// it has finished (glFinish). On a GPU the two differ by the driver's overhead; on software GL
// (llvmpipe) the wall time is the honest one: llvmpipe shades vertices in the draw calls and
// clears and rasterises at the flush, which its timestamps do not fully see. CPU-side work is what
// the frame spends outside the passes and the read-back: LOD selection, uniforms, accumulation,
// the conversion to the output image.
struct PassTiming {
  double gl_ms = 0, wall_ms = 0;
};
struct FrameTiming {
  std::vector<std::pair<std::string, PassTiming>> passes;  // in the order they ran
  double readback_ms = 0, total_ms = 0;
  double cpuMs() const;
  PassTiming& pass(const std::string& name);  // added if new
  FrameTiming& operator+=(const FrameTiming& other);
};

// Times the passes of one sample: at a pass's start a GL timestamp and the CPU clock; at its end
// glFinish (software GL rasterises at the flush, and both clocks must see the pass done), then
// both again. The timestamps are read when the sample is done.
class PassClock {
 public:
  PassClock(const GlApi& gl, const GLuint* queries, int max_passes) : gl_(gl), queries_(queries), max_(max_passes) {}
  void begin(const std::string& name) {
    DUSK_CHECK(count_ < max_, "PassClock: more than {} passes", max_);
    names_[static_cast<size_t>(count_)] = name;
    gl_.QueryCounter(queries_[2 * count_], GL_TIMESTAMP);
    start_ = std::chrono::steady_clock::now();
  }
  void end() {
    gl_.Finish();
    wall_[static_cast<size_t>(count_)] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    gl_.QueryCounter(queries_[2 * count_ + 1], GL_TIMESTAMP);
    ++count_;
  }
  void addTo(FrameTiming& timing) const {
    gl_.Finish();
    for (int i = 0; i < count_; ++i) {
      GLuint64 ns[2] = {0, 0};
      for (int k = 0; k < 2; ++k) gl_.GetQueryObjectui64v(queries_[2 * i + k], GL_QUERY_RESULT, &ns[k]);
      PassTiming& t = timing.pass(names_[static_cast<size_t>(i)]);
      t.gl_ms += static_cast<double>(ns[1] - ns[0]) * 1e-6;
      t.wall_ms += wall_[static_cast<size_t>(i)];
    }
  }

 private:
  const GlApi& gl_;
  const GLuint* queries_;
  int max_, count_ = 0;
  std::array<std::string, 16> names_{};
  std::array<double, 16> wall_{};
  std::chrono::steady_clock::time_point start_;
};

}  // namespace dusk::gl
