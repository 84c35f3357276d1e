// Triangle mesh in memory, as the generators produce and the mesh writers consume it.
//
// Conventions: right-handed, Y up (glTF's), counter-clockwise front faces, metres unless a
// generator documents otherwise. Optional attributes are empty or have one entry per vertex.
// UVs follow glTF: (0,0) is the top-left of the image, v grows downward. Tangents are xyz plus a
// handedness sign w (bitangent = cross(normal, tangent.xyz) * w), as glTF defines TANGENT.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace dusk {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> tangents;
  std::vector<uint32_t> indices;  // three per triangle

  size_t vertexCount() const { return positions.size(); }
  size_t triangleCount() const { return indices.size() / 3; }
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

// Axis-aligned bounds of the positions (zero bounds for an empty mesh).
Bounds computeBounds(const std::vector<glm::vec3>& positions);

}  // namespace dusk
