#version 450 core
// Glow in one pass, as the report first wrote it: the same Gaussian over the whole
// (2 radius + 1)² square, N² lookups a pixel (for comparison with the separable glow).
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "post/common.glsl"
uniform float radius;
uniform float threshold;
uniform float strength;
void main() {
  vec2 uv = pixelUv();
  int n = int(ceil(radius));
  float sigma = max(radius / 2.0, 0.5);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int j = -n; j <= n; ++j) {
    for (int i = -n; i <= n; ++i) {
      float w = exp(-0.5 * float(i * i + j * j) / (sigma * sigma));
      sum += w * max(inputAt(uv + vec2(i, j) / resolution) - threshold, 0.0);
      total += w;
    }
  }
  fragment = vec4(inputHere() + strength * sum / total, 1.0);
}
