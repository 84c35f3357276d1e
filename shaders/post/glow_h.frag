#version 450 core
// Glow, pass 1 of 2 (report 6.2.2, separable): the bright part (above `threshold`) blurred along
// x with a Gaussian of 2 radius + 1 taps.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "post/common.glsl"
uniform float radius;
uniform float threshold;
void main() {
  vec2 uv = pixelUv();
  int n = int(ceil(radius));
  float sigma = max(radius / 2.0, 0.5);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = -n; i <= n; ++i) {
    float w = exp(-0.5 * float(i * i) / (sigma * sigma));
    sum += w * max(inputAt(uv + vec2(float(i) / resolution.x, 0.0)) - threshold, 0.0);
    total += w;
  }
  fragment = vec4(sum / total, 1.0);
}
