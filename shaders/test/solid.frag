#version 450 core
// Test shader: a uniform colour, with its luminance in alpha (exercises #include).
#include "common/color.glsl"
uniform vec4 color;
in vec2 uv;
out vec4 fragment;
void main() { fragment = vec4(color.rgb, luminance(color.rgb)); }
