// Aerial perspective; see aerial_perspective.h.
#include "dusk/atmosphere/aerial_perspective.h"

#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "dusk/parallel.h"

namespace dusk::atmosphere {

AerialVolume computeAerialPerspective(const Tables& tables, const glm::dvec3& camera, const std::vector<glm::dvec3>& directions, int width,
                                      int height, const glm::dvec3& sun, int depth, double max_distance, int jobs) {
  const Parameters& p = tables.parameters;
  AerialVolume v{width, height, depth, max_distance, {}, {}};
  const size_t n = static_cast<size_t>(width) * height * depth;
  v.inscatter.resize(n);
  v.transmittance.resize(n);
  const glm::dvec3 centre(0.0, -p.bottom_radius, 0.0);
  constexpr int kSubsteps = 2;
  parallelFor(static_cast<size_t>(width) * height, jobs, [&](size_t column) {
    const glm::dvec3 d = directions[column];
    const double nu = glm::dot(d, sun);
    const double phase_r = rayleighPhase(nu), phase_m = miePhase(p.mie_g, nu);
    glm::dvec3 throughput(1.0), light(0.0);
    double t0 = 0.0;
    for (int k = 0; k < depth; ++k) {
      const double s = static_cast<double>(k + 1) / depth, t1 = max_distance * s * s, dt = (t1 - t0) / kSubsteps;
      for (int j = 0; j < kSubsteps; ++j) {
        const glm::dvec3 x = camera + d * (t0 + (j + 0.5) * dt) - centre;
        const double r = std::max(glm::length(x), p.bottom_radius);
        const double h = r - p.bottom_radius, mu_s = glm::dot(x, sun) / glm::length(x);
        const Medium m = mediumAt(p, h);
        const glm::dvec3& rayleigh = m.rayleigh;
        const double mie = m.mie;
        const glm::dvec3& sigma_t = m.extinction;
        const glm::dvec3 step_t = glm::exp(-sigma_t * dt);
        const glm::dvec3 sun_t = transmittanceToSun(p, tables.transmittance, r, mu_s);
        const glm::dvec3 source =
            sun_t * (rayleigh * phase_r + glm::dvec3(mie * phase_m)) + tables.multiple_scattering.inscattered(p, x, sun, d, m);
        light += throughput * source * (1.0 - step_t) / sigma_t;
        throughput *= step_t;
      }
      const size_t i = (static_cast<size_t>(k) * height * width) + column;
      v.inscatter[i] = glm::vec3(light);
      v.transmittance[i] = glm::vec3(throughput);
      t0 = t1;
    }
  });
  return v;
}

}  // namespace dusk::atmosphere
