#version 450 core
// Ghosting motion blur (report 6.2.1): the image blended with the previous frame's final image
// (an accumulation of all before it), so old frames fade out geometrically. Frame-dependent.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "post/common.glsl"
uniform sampler2D finalImage0;
uniform float persistence;  // the previous final image's share
void main() {
  fragment = vec4(mix(inputHere(), texelFetch(finalImage0, ivec2(gl_FragCoord.xy), 0).rgb, persistence), 1.0);
}
