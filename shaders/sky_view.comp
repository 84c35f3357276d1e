#version 450 core
// The frame's sky-view table (dusk/atmosphere/sky_view.h, Hillaire 2020 section 5.3) on the GPU:
// one invocation a texel, skyLight's march (tables.h) along the texel's view, in cd/m2, packed as the sky
// pass reads it (render/scene/sky.cpp): `sky_light` the multiple scattering and the ground plus
// the Rayleigh single scattering with its phase, alpha the luminance of the transmittance along the
// view; `sky_mie` the Mie single scattering without its phase. Rows 0..h-1 are the half above the
// horizon, h..2h-1 the half below (sky_view.h's mappings).
layout(local_size_x = 8, local_size_y = 8) in;
#include "common/atmosphere.glsl"
layout(rgba32f, binding = 0) uniform writeonly image2D sky_light;
layout(rgba32f, binding = 1) uniform writeonly image2D sky_mie;
uniform float view_radius;   // m, from the planet's centre
uniform float view_sun_mu;   // the sun's zenith cosine
uniform ivec2 view_size;     // the width and the rows of a half
uniform int view_steps;
uniform bool ground_lit_by_sky;  // the ground's light: the sun's, and with this the sky's
uniform float view_illuminance; // lx: the light's scale (per unit solar irradiance to cd/m2)


void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= view_size.x || texel.y >= 2 * view_size.y) return;
  bool above = texel.y < view_size.y;
  float r = view_radius, mu_s = view_sun_mu;
  // The horizon's zenith angle, pi - asin(R / r), as pi / 2 plus the dip atan(sqrt(r^2 - R^2) / R) (float keeps it).
  float theta_h = 0.5 * ATM_PI + atan(sqrt(max(atmSquares(r, atm_bottom), 0.0)) / atm_bottom);
  float x = float(above ? texel.y : texel.y - view_size.y) / float(view_size.y - 1);
  float theta = above ? min(theta_h * (1.0 - (1.0 - x) * (1.0 - x)), theta_h - 1e-6) : max(theta_h + (ATM_PI - theta_h) * x * x, theta_h + 1e-6);
  float mu = cos(theta), sin_v = sqrt(max(1.0 - mu * mu, 0.0)), sin_s = sqrt(max(1.0 - mu_s * mu_s, 0.0));
  float nu = clamp(mu * mu_s + sin_v * sin_s * cos(ATM_PI * float(texel.x) / float(view_size.x - 1)), -1.0, 1.0);
  // The view in the x-y plane (the point on the y axis), the sun placed to give mu_s and nu.
  vec3 view = vec3(sin_v, mu, 0.0);
  float sun_x = sin_v > 1e-6 ? (nu - mu * mu_s) / sin_v : 0.0;
  vec3 sun = vec3(sun_x, mu_s, sqrt(max(1.0 - sun_x * sun_x - mu_s * mu_s, 0.0)));
  // Below the horizon every ray of the half meets the ground, above it none does.
  float t_max = above ? atmDistanceToTop(r, mu) : atmDistanceToBottom(r, mu);
  vec3 origin = vec3(0.0, r, 0.0), transmittance = vec3(1.0), rayleigh = vec3(0.0), mie = vec3(0.0), rest = vec3(0.0);
  for (int k = 0; k < view_steps; ++k) {
    float s0 = float(k) / float(view_steps), s1 = float(k + 1) / float(view_steps);
    float dt = t_max * (s1 * s1 - s0 * s0);
    vec3 y = origin + view * (0.5 * t_max * (s0 * s0 + s1 * s1));
    float r_y = length(y);
    AtmMedium m = atmMediumAt(r_y - atm_bottom);
    vec3 weight = transmittance * atmSegment(m.extinction, dt);
    vec3 sun_t = atmTransmittanceToSun(r_y, dot(y, sun) / r_y);
    rayleigh += weight * sun_t * m.rayleigh;
    mie += weight * sun_t * m.mie;
    rest += weight * atmInscattered(y, sun, view, m);
    transmittance *= exp(-m.extinction * dt);
  }
  if (!above) {
    float mu_g = dot(normalize(origin + view * t_max), sun);
    vec3 light = atmTransmittanceToSun(atm_bottom, mu_g) * max(mu_g, 0.0);
    if (ground_lit_by_sky) light += atmIrradiance(atm_bottom, mu_g);
    rest += transmittance * light * atm_ground_albedo / ATM_PI;
  }
  imageStore(sky_light, texel, vec4(view_illuminance * (rest + rayleigh * atmRayleighPhase(nu)), dot(transmittance, vec3(0.2126, 0.7152, 0.0722))));
  imageStore(sky_mie, texel, vec4(view_illuminance * mie, 1.0));
}
