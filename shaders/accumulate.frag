#version 450 core
// Adds one sample's colour, weighted by 1 / samples, into the accumulation target (drawn with
// additive blending over a full-screen triangle).
uniform sampler2D image0;
uniform float weight;
out vec4 color;
void main() { color = texelFetch(image0, ivec2(gl_FragCoord.xy), 0) * weight; }
