// What every render pass of a sample shares: the view, the light, the time, the wind, and the
// terrain's maps (grass stands on them, water reads the depth under it).
#pragma once

#include <array>
#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/gl/gl_api.h"
#include "render/gl/shader.h"
#include "render/scene/animation.h"
#include "render/sun.h"

namespace dusk::render {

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


struct PassView {
  glm::dmat4 view{1.0}, projection{1.0};  // this sample's (jittered) projection
  glm::dvec3 eye{0.0};            // of this view (a lens sample's eye is off the pinhole)
  glm::dvec3 placement_eye{0.0};  // the pinhole eye: what grass placement and the LOD follow
  glm::dvec3 forward{0.0, 0.0, -1.0};
  double seconds = 0;  // scene time of the sample
  Sun sun;
  WindState wind{};
  glm::mat4 viewProjection() const { return glm::mat4(projection * view); }
};

// The terrain's heightmap (R32F, metres) and normal map on the GPU, and where they lie: texel
// (i, j) is at world x = (i - (width - 1) / 2) texel_size, z = (j - (height - 1) / 2) texel_size.
struct TerrainMaps {
  GLuint heights = 0, normals = 0;
  int width = 0, height = 0;
  float texel_size = 1;
  float lowest = 0, highest = 0;  // metres
  int stride = 1;                 // texels per quad of the finest LOD level
};

// Times the passes of one sample: at a pass's start a GL timestamp and the CPU clock; at its end
// glFinish (software GL rasterises at the flush, and both clocks must see the pass done), then
// both again. The timestamps are read when the sample is done.
class PassClock {
 public:
  PassClock(const GlApi& gl, const GLuint* queries, int max_passes) : gl_(gl), queries_(queries), max_(max_passes) {}
  void begin(const std::string& name) {
    if (count_ == max_) throw std::logic_error("PassClock: too many passes");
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

// Sets sun_direction, sun_color, ambient and camera_position (where the program has them).
void setLightUniforms(const GlApi& gl, const Program& program, const Sun& sun, const glm::dvec3& eye);
// Sets heightmap (texture unit `unit`), map_size, texel_size and mesh_stride.
void setTerrainUniforms(const GlApi& gl, const Program& program, const TerrainMaps& maps, int heights_unit);

}  // namespace dusk::render
