#version 450 core
// Auto-exposure's measurement: each texel of a small target averages the log luminance of a 4x4
// grid of points over its block of the image.
#include "post/common.glsl"
#include "common/color.glsl"
uniform vec2 block;  // the target's texel in input uv units
void main() {
  vec2 base = (gl_FragCoord.xy - 0.5) * block;
  float sum = 0.0;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) sum += log(max(luminance(inputAt(base + (vec2(i, j) + 0.5) * 0.25 * block)), 1e-6));
  }
  fragment = vec4(sum / 16.0, 0.0, 0.0, 1.0);
}
