#version 450 core
// Post depth of field, vertical pass.
#include "post/dof_common.glsl"
void main() { fragment = vec4(defocused(pixelUv(), vec2(0.0, 1.0)), 1.0); }
