// An indexed triangle mesh on the GPU: one per-vertex attribute (location 0, `components` floats)
// and, optionally, one per-instance attribute block (locations 1.., instanced draws).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dusk/gl/gl_api.h"
#include "dusk/gl/object.h"

namespace dusk::gl {

class GpuMesh {
 public:
  GpuMesh() = default;
  void upload(const GlApi& gl, const float* data, size_t floats, int components, const std::vector<uint32_t>& indices);
  // Per-instance data: `vec4s_per_instance` vec4 attributes at locations 1, 2, ..., one set per
  // instance (`data` holds instances x vec4s_per_instance x 4 floats).
  void uploadInstances(const std::vector<float>& data, int vec4s_per_instance);
  void draw() const;
  void drawInstanced(GLsizei instances) const;
  GLsizei instances() const { return instance_count_; }

 private:
  const GlApi* gl_ = nullptr;
  VertexArray vao_;
  Buffer vertices_, indices_, instance_buffer_;
  GLsizei count_ = 0, instance_count_ = 0;
};

}  // namespace dusk::gl
