#version 450 core
// Glow, pass 2 of 2: the horizontally blurred bright part blurred along y, added to the effect's
// input with `strength` (2N lookups a pixel instead of N²).
#include "post/common.glsl"
uniform sampler2D image1;
uniform float radius;
uniform float strength;
void main() {
  vec2 uv = pixelUv();
  int n = int(ceil(radius));
  float sigma = max(radius / 2.0, 0.5);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = -n; i <= n; ++i) {
    float w = exp(-0.5 * float(i * i) / (sigma * sigma));
    sum += w * inputAt(uv + vec2(0.0, float(i) / resolution.y));
    total += w;
  }
  fragment = vec4(texelFetch(image1, ivec2(gl_FragCoord.xy), 0).rgb + strength * sum / total, 1.0);
}
