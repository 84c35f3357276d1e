#version 450 core
// Edge detection: a Sobel filter over log depth and luminance; edges darkened by `strength`.
#include "post/common.glsl"
#include "common/color.glsl"
uniform float strength;
uniform float sensitivity;
float signal(vec2 uv) { return log(distanceAt(uv)) + 4.0 * luminance(inputAt(uv)); }
void main() {
  vec2 uv = pixelUv(), px = 1.0 / resolution;
  float s[9];
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) s[j * 3 + i] = signal(uv + vec2(i - 1, j - 1) * px);
  }
  float gx = s[2] + 2.0 * s[5] + s[8] - s[0] - 2.0 * s[3] - s[6];
  float gy = s[6] + 2.0 * s[7] + s[8] - s[0] - 2.0 * s[1] - s[2];
  float edge = clamp(sensitivity * length(vec2(gx, gy)), 0.0, 1.0);
  fragment = vec4(inputHere() * (1.0 - strength * edge), 1.0);
}
