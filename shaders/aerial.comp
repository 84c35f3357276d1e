#version 450 core
// The frame's aerial perspective (dusk/atmosphere/aerial_perspective.h) on the GPU: one invocation
// a froxel column, marched from the camera through the volume's slices (slice k ends at distance
// D ((k + 1) / n)^2, two segments a slice), the sun's light scattered once and the orders >= 2 of
// the multiple-scattering table; each slice stores the light in-scattered (cd/m2) and the
// transmittance from the camera (common/aerial.glsl reads them).
layout(local_size_x = 8, local_size_y = 8) in;
#include "common/atmosphere.glsl"
layout(rgba32f, binding = 0) uniform writeonly image3D aerial_inscatter_image;
layout(rgba32f, binding = 1) uniform writeonly image3D aerial_transmittance_image;
uniform sampler2D aerial_directions;   // the columns' view directions (world)
uniform vec3 aerial_camera;            // m, from the planet's centre
uniform vec3 aerial_sun;
uniform float aerial_reach;            // D, m
uniform float aerial_illuminance;      // lx: the light's scale (per unit solar irradiance to cd/m2)

void main() {
  ivec3 size = imageSize(aerial_inscatter_image);
  ivec2 column = ivec2(gl_GlobalInvocationID.xy);
  if (column.x >= size.x || column.y >= size.y) return;
  vec3 d = texelFetch(aerial_directions, column, 0).xyz;
  float nu = dot(d, aerial_sun);
  float phase_r = atmRayleighPhase(nu), phase_m = atmMiePhase(nu);
  vec3 throughput = vec3(1.0), light = vec3(0.0);
  float t0 = 0.0;
  for (int k = 0; k < size.z; ++k) {
    float s = float(k + 1) / float(size.z), t1 = aerial_reach * s * s, dt = 0.5 * (t1 - t0);
    for (int j = 0; j < 2; ++j) {
      vec3 x = aerial_camera + d * (t0 + (float(j) + 0.5) * dt);
      float r = max(length(x), atm_bottom);
      AtmMedium m = atmMediumAt(r - atm_bottom);
      vec3 sun_t = atmTransmittanceToSun(r, dot(x, aerial_sun) / length(x));
      vec3 source = sun_t * (m.rayleigh * phase_r + vec3(m.mie * phase_m)) + atmInscattered(x, aerial_sun, d, m);
      light += throughput * source * atmSegment(m.extinction, dt);
      throughput *= exp(-m.extinction * dt);
    }
    imageStore(aerial_inscatter_image, ivec3(column, k), vec4(aerial_illuminance * light, 1.0));
    imageStore(aerial_transmittance_image, ivec3(column, k), vec4(throughput, 1.0));
    t0 = t1;
  }
}
