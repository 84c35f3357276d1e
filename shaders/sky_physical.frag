#version 450 core
// The physical sky (sky.model: physical): the sky-view table of the frame's sun
// (dusk/atmosphere/sky_view.h: Hillaire 2020's table with Bruneton's split; the Rayleigh phase is
// applied per texel, the Mie phase here, per pixel, for a sharp aureole), the sun's limb-darkened
// disc through the air's transmittance toward the sun, and the stars and the night sky's airglow
// through the transmittance's luminance along the view; the planar clouds over them
// (common/clouds.glsl, lit by the physical sun and sky). Radiance in cd/m2.
#include "common/sky.glsl"
#include "common/clouds.glsl"
// kStars: false with the sun above the horizon, where the stars add under 0.1% to any pixel (two
// programs: llvmpipe shades both sides of a branch).
#include "generated/sky_stars.glsl"
in vec3 direction;
uniform sampler2D sky_light;          // cd/m2: Rayleigh (phase applied), multiple scattering, the ground; a: transmittance
uniform sampler2D sky_mie;            // cd/m2: Mie single scattering without its phase
uniform vec3 sun_transmittance;       // toward the sun, from the camera
uniform sampler2D stars;              // cd/m2
uniform vec3 sun_direction;
uniform vec3 sun_color;               // the sun's and the sky's light on the clouds (light::Sun)
uniform vec3 ambient;
uniform vec3 camera_position;
uniform vec3 sun_reference;           // the table's sun (the frame's), for the azimuth
uniform vec2 view_size;               // the table's width and the height of each half
uniform float horizon_zenith;         // radians
uniform float mie_g;
uniform float solar_illuminance;      // lx
uniform float sun_angular_radius;     // radians
uniform float sun_disc_cosine;        // its cosine
uniform float limb_darkening;         // linear law coefficient u
uniform float night_luminance;        // cd/m2
out vec4 fragment;

float miePhase(float g, float nu) {
  float k = 1.0 + g * g - 2.0 * g * nu;
  return 3.0 / (8.0 * PI) * (1.0 - g * g) * (1.0 + nu * nu) / ((2.0 + g * g) * k * sqrt(k));
}

void main() {
  vec3 d = normalize(direction);
  float theta = acos(clamp(d.y, -1.0, 1.0));
  vec2 h = d.xz, hs = sun_reference.xz;
  float phi = length(h) < 1e-6 || length(hs) < 1e-6 ? 0.0 : acos(clamp(dot(normalize(h), normalize(hs)), -1.0, 1.0));
  bool above = theta < horizon_zenith;
  float x = above ? 1.0 - sqrt(clamp(1.0 - theta / horizon_zenith, 0.0, 1.0))
                  : sqrt(clamp((theta - horizon_zenith) / (PI - horizon_zenith), 0.0, 1.0));
  vec2 uv = vec2((0.5 + phi / PI * (view_size.x - 1.0)) / view_size.x,
                 ((above ? 0.0 : view_size.y) + 0.5 + x * (view_size.y - 1.0)) / (2.0 * view_size.y));
  float nu = dot(d, sun_direction);
  vec4 light = texture(sky_light, uv);
  vec3 color = light.rgb + texture(sky_mie, uv).rgb * miePhase(mie_g, nu);
  if (above) {
    vec3 night = vec3(night_luminance);
    if (kStars) night += texture(stars, equirect(d)).rgb;
    color += light.a * night;
    if (nu > sun_disc_cosine) {  // the disc
      float rho = min(acos(min(nu, 1.0)) / sun_angular_radius, 1.0);  // 0 at the disc's centre, 1 at its limb
      float center = solar_illuminance / (PI * sun_angular_radius * sun_angular_radius * (1.0 - limb_darkening / 3.0));
      color += sun_transmittance * center * (1.0 - limb_darkening * (1.0 - sqrt(1.0 - rho * rho)));
    }
  }
  fragment = vec4(withClouds(color, d, camera_position, sun_direction, sun_color, ambient), 1.0);
}
