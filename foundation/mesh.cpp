#include "dusk/mesh.h"

#include <glm/common.hpp>

namespace dusk {

Bounds computeBounds(const std::vector<glm::vec3>& positions) {
  if (positions.empty()) return {};
  Bounds b{positions[0], positions[0]};
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

}  // namespace dusk
