// The atmosphere on the GPU: the GLSL twin of dusk/atmosphere/model.h and tables.h (the medium,
// the distances to the top and the ground, the transmittance table's mapping and the transmittance
// to the sun, ScatteringTable::inscattered and the march of skyLight), for the tables that the
// renderer makes every frame: the sky-view table (sky_view.comp) and the aerial perspective
// (aerial.comp). E. Bruneton, "Precomputed Atmospheric Scattering: a New Implementation" (2017)
// and S. Hillaire, "A Scalable and Production Ready Sky and Atmosphere Rendering Technique" (EGSR
// 2020); the model and its references are in docs/atmosphere.md.
//
// Lengths are metres, as on the CPU. The tables are sampled bilinearly between texel centres, as
// the CPU's Table::sample and Table::sampleLog (the logarithms' table). Where float loses what
// double keeps (r^2 - R^2 at the ground, 1 - exp(-x) for a thin segment) the expressions are
// rearranged.
const float ATM_PI = 3.14159265358979;

uniform float atm_bottom;           // m, the ground's radius
uniform float atm_top;              // m, the atmosphere's
uniform vec3 atm_rayleigh;          // 1/m at the ground
uniform float atm_rayleigh_height;  // m
uniform float atm_mie_scattering;   // 1/m at the ground
uniform float atm_mie_extinction;   // 1/m at the ground
uniform float atm_mie_height;       // m
uniform float atm_mie_g;
uniform vec3 atm_ozone;             // 1/m at the tent's peak
uniform vec3 atm_ozone_layer;       // m: the tent's bottom, peak and top
uniform float atm_ground_albedo;
uniform float atm_sun_radius;       // radians
uniform vec2 atm_mie_legendre;      // chi_1, chi_2 (miePhaseLegendre)
uniform sampler2D atm_transmittance;  // tables.h's, RGB
uniform sampler2D atm_scattering;     // six planes side by side: log(fluence / 4 pi), then the five shape ratios
uniform sampler2D atm_irradiance;     // log of tables.h's irradiance

struct AtmMedium {
  vec3 rayleigh;
  float mie;
  vec3 extinction;
};

AtmMedium atmMediumAt(float h) {
  float above = max(h, 0.0);
  float rayleigh = exp(-above / atm_rayleigh_height), mie = exp(-above / atm_mie_height);
  vec3 o = atm_ozone_layer;
  float ozone = h <= o.x || h >= o.z ? 0.0 : h <= o.y ? (h - o.x) / (o.y - o.x) : (o.z - h) / (o.z - o.y);
  AtmMedium m;
  m.rayleigh = atm_rayleigh * rayleigh;
  m.mie = atm_mie_scattering * mie;
  m.extinction = max(m.rayleigh + vec3(atm_mie_extinction * mie) + atm_ozone * ozone, vec3(1e-30));
  return m;
}

// (1 - exp(-sigma dt)) / sigma, the segment's integral of its own transmittance.
vec3 atmSegment(vec3 sigma, float dt) {
  vec3 x = sigma * dt;
  return mix((1.0 - exp(-x)) / sigma, dt * (1.0 - 0.5 * x), lessThan(x, vec3(1e-3)));
}

// r^2 - R^2 as (r - R)(r + R), which float keeps at the ground.
float atmSquares(float r, float big_r) { return (r - big_r) * (r + big_r); }

float atmDistanceToTop(float r, float mu) {
  float rm = r * mu;
  return max(-rm + sqrt(max(rm * rm - atmSquares(r, atm_top), 0.0)), 0.0);
}
// The nearer root as (r^2 - R^2) / (-r mu + sqrt(...)): no cancellation for a ray that looks down
// from just above the ground.
float atmDistanceToBottom(float r, float mu) {
  float rm = r * mu, q = -rm + sqrt(max(rm * rm - atmSquares(r, atm_bottom), 0.0));
  return q > 0.0 ? max(atmSquares(r, atm_bottom) / q, 0.0) : 0.0;
}

// A table's texel coordinates of a point x in [0, 1]^2 spanning its texel centres, in the plane
// `k` of `planes` side by side (the filtering is the sampler's: bilinear, as the CPU's tables).
vec2 atmUv(vec2 x, ivec2 size, int k, int planes) {
  vec2 plane = vec2(size) / vec2(planes, 1);
  return (vec2(k * plane.x, 0.0) + 0.5 + clamp(x, 0.0, 1.0) * (plane - 1.0)) / vec2(size);
}
// A table of logarithms: the light, zero below the CPU's floor (1e-30).
vec3 atmFromLog(vec3 l) { return mix(exp(l), vec3(0.0), lessThanEqual(l, vec3(-69.0775))); }

// Bruneton's GetTransmittanceTextureUvFromRMu, in unit ranges.
vec3 atmTransmittanceToTop(float r, float mu) {
  float big_h = sqrt(atmSquares(atm_top, atm_bottom)), rho = sqrt(max(atmSquares(r, atm_bottom), 0.0));
  float d = atmDistanceToTop(r, mu), d_min = atm_top - r, d_max = rho + big_h;
  float x_mu = d_max > d_min ? (d - d_min) / (d_max - d_min) : 0.0;
  return texture(atm_transmittance, atmUv(vec2(x_mu, rho / big_h), textureSize(atm_transmittance, 0), 0, 1)).rgb;
}

// The fraction of the sun's disc above the horizon (Bruneton's smooth step) times the table's.
vec3 atmTransmittanceToSun(float r, float mu_s) {
  float sin_h = atm_bottom / r, cos_h = -sqrt(max(atmSquares(r, atm_bottom), 0.0)) / r;
  float visible = smoothstep(-sin_h * atm_sun_radius, sin_h * atm_sun_radius, mu_s - cos_h);
  return visible <= 0.0 ? vec3(0.0) : atmTransmittanceToTop(r, max(mu_s, cos_h)) * visible;
}

// The (sun, altitude) tables' u and v (sunCoordinate, altitudeCoordinate): rows crowded toward the
// ground.
float atmSunCoordinate(float mu_s) { return clamp(mu_s * 0.5 + 0.5, 0.0, 1.0); }
float atmAltitudeCoordinate(float r) { return sqrt(clamp((r - atm_bottom) / (atm_top - atm_bottom), 0.0, 1.0)); }

// The sky's irradiance table (per unit solar irradiance) at radius r, the sun at zenith cosine mu_s.
vec3 atmIrradiance(float r, float mu_s) {
  vec2 uv = vec2(atmSunCoordinate(mu_s), atmAltitudeCoordinate(r));
  return atmFromLog(texture(atm_irradiance, atmUv(uv, textureSize(atm_irradiance, 0), 0, 1)).rgb);
}

float atmRayleighPhase(float nu) { return 3.0 / (16.0 * ATM_PI) * (1.0 + nu * nu); }
float atmMiePhase(float nu) {
  float g = atm_mie_g, k = 1.0 + g * g - 2.0 * g * nu;
  return 3.0 / (8.0 * ATM_PI) * (1.0 - g * g) / (2.0 + g * g) * (1.0 + nu * nu) / (k * sqrt(k));
}

// ScatteringTable::inscattered: the light of orders >= 2 scattered per unit length toward `view`
// at y (from the planet's centre) by the medium m, from the fluence and its moments.
vec3 atmInscattered(vec3 y, vec3 sun, vec3 view, AtmMedium m) {
  float r = length(y);
  vec3 up = y / r;
  float mu_s = dot(up, sun);
  vec3 toward_sun = sun - up * mu_s;
  float horizontal = length(toward_sun);
  toward_sun = horizontal > 1e-6 ? toward_sun / horizontal : normalize(cross(up, abs(up.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 0, 1)));
  float v_up = dot(view, up), v_sun = dot(view, toward_sun);
  float v_across = max(0.0, 1.0 - v_up * v_up - v_sun * v_sun);
  ivec2 size = textureSize(atm_scattering, 0);
  vec2 x = vec2(atmSunCoordinate(mu_s), atmAltitudeCoordinate(r));
  vec3 plane[6];
  for (int k = 0; k < 6; ++k) plane[k] = texture(atm_scattering, atmUv(x, size, k, 6)).rgb;
  vec3 psi = atmFromLog(plane[0]);
  // v.M.v / F and J.v / F, trace M = F giving the component across.
  vec3 q = plane[3] * (v_up * v_up) + plane[4] * (v_sun * v_sun) + (1.0 - plane[3] - plane[4]) * v_across + plane[5] * (2.0 * v_up * v_sun);
  vec3 j = plane[1] * v_up + plane[2] * v_sun;
  vec3 rayleigh = psi * (1.0 + 0.25 * (3.0 * q - 1.0));
  vec3 mie = max(psi * (1.0 + 3.0 * atm_mie_legendre.x * j + 2.5 * atm_mie_legendre.y * (3.0 * q - 1.0)), vec3(0.0));
  return m.rayleigh * rayleigh + m.mie * mie;
}
