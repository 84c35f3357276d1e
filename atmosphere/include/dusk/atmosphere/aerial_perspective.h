// Aerial perspective: the light the air adds between the camera and what it sees, and the
// transmittance it leaves, in a volume over the camera's frustum (Hillaire 2020, section 5.4's
// camera volume, "froxels"), once per frame: here on the CPU, the reference that the renderer's
// GPU version (scene/atmosphere_gpu.h, shaders/aerial.comp) is tested against. Chosen over a
// per-pixel march because it costs the GPU two texture reads per pixel whatever the resolution
// (llvmpipe), and the air changes slowly across the screen; its one fault, light leaking across a
// silhouette between near and far surfaces, is bounded by the froxels' depth (the slice holds the
// distance).
//
// Slice k of `depth` holds the integral from the camera to the distance D ((k + 1) / depth)^2 (D:
// max_distance), dense near the camera where the haze changes fastest in depth. The in-scattered
// light is that of skyLight's integrand (single scattering through the transmittance table, with
// its phase functions, plus the multiple-scattering table's) per unit solar irradiance; no shadows
// of terrain. World frame: y up, the ground (radius bottom_radius) at y = 0 below the camera.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "dusk/atmosphere/tables.h"

namespace dusk::atmosphere {

struct AerialVolume {
  int width = 0, height = 0, depth = 0;
  double max_distance = 0.0;  // m
  std::vector<glm::vec3> inscatter, transmittance;  // x fastest, then y, then the slice
};

// `directions`: width x height unit view directions (x fastest), the froxel columns' centres.
AerialVolume computeAerialPerspective(const Tables& tables, const glm::dvec3& camera, const std::vector<glm::dvec3>& directions, int width,
                                      int height, const glm::dvec3& sun, int depth, double max_distance, int jobs);

}  // namespace dusk::atmosphere
