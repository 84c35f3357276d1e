// Post depth of field (report 6.2.3): each pixel's blur from how far its depth is from the focus
// (the depth at the screen's centre, or a fixed distance), sampled with the report's half-circle
// kernel with squared weights, first along x, then along y.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "post/common.glsl"
uniform float focus_distance;  // metres; 0: the depth at the centre of the screen
uniform float radius;          // pixels of blur at full defocus
uniform float range;           // metres of depth difference for full defocus

vec3 defocused(vec2 uv, vec2 axis) {
  float focus = focus_distance > 0.0 ? focus_distance : distanceAt(vec2(0.5));
  float offset = radius * clamp(abs(distanceAt(uv) - focus) / range, 0.0, 1.0);
  const int n = 8;
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = -n; i <= n; ++i) {
    float x = float(i) / float(n);
    float w = 1.0 - x * x;  // the half circle sqrt(1 - x²), squared
    sum += w * inputAt(uv + axis * x * offset / resolution);
    total += w;
  }
  return sum / total;
}
