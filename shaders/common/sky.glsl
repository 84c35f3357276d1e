// Sky helpers: dome texture coordinates (the bake stage's conventions, Y up).
const float PI = 3.14159265358979;

// The sky gradient's v: 0 at the zenith, 1 at the horizon (and below it).
float domeV(vec3 d) { return clamp(acos(clamp(d.y, 0.0, 1.0)) / (0.5 * PI), 0.0, 1.0); }

// The equirectangular star map's coordinates (star_field: u = 0.5 + atan2(-z, x) / 2pi, v = acos(y) / pi).
vec2 equirect(vec3 d) { return vec2(0.5 + atan(-d.z, d.x) / (2.0 * PI), acos(clamp(d.y, -1.0, 1.0)) / PI); }
