#version 450 core
// Exposure before the display view: the image times `scale` (2^-EV100 manually, or the
// auto-exposure's adapted key / average luminance).
#include "post/common.glsl"
uniform float scale;
void main() { fragment = vec4(inputHere() * scale, 1.0); }
