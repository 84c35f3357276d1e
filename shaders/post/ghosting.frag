#version 450 core
// Ghosting motion blur (report 6.2.1): the image blended with the previous frame's final image
// (an accumulation of all before it), so old frames fade out geometrically. Frame-dependent.
#include "post/common.glsl"
uniform sampler2D finalImage0;
uniform float persistence;  // the previous final image's share
void main() {
  vec2 uv = pixelUv();
  fragment = vec4(mix(inputAt(uv), texture(finalImage0, uv).rgb, persistence), 1.0);
}
