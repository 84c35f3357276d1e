#version 450 core
// Post depth of field, horizontal pass.
#include "post/dof_common.glsl"
void main() { fragment = vec4(defocused(pixelUv(), vec2(1.0, 0.0)), 1.0); }
