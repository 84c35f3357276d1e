#version 450 core
// Underwater: the image wobbling with time, tinted and fogged toward the water's colour with
// distance.
#include "post/common.glsl"
uniform float time;
uniform vec3 color;        // the water's scattering colour (scene-linear)
uniform float visibility;  // metres: distance to 63% fog
uniform float wobble;      // pixels
void main() {
  vec2 uv = pixelUv();
  vec2 w = wobble / resolution * vec2(sin(uv.y * 37.0 + time * 1.7), cos(uv.x * 29.0 + time * 1.3));
  float fog = 1.0 - exp(-distanceAt(uv + w) / visibility);
  fragment = vec4(mix(inputAt(uv + w) * color * 4.0, color, fog), 1.0);
}
