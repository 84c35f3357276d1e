// What every post effect may read (bound by dusk when a shader declares it; render/post/stack.h):
// image0 the pass's input, image1 the effect's input, finalImage0 the previous frame's final
// image, depth the frame's depth (GL window depth of its pinhole sample), time (scene seconds),
// resolution (pixels) and near_far (the depth range, metres).
uniform sampler2D image0;
uniform vec2 resolution;
out vec4 fragment;

vec2 pixelUv() { return gl_FragCoord.xy / resolution; }
vec3 inputAt(vec2 uv) { return texture(image0, uv).rgb; }
vec3 inputHere() { return texelFetch(image0, ivec2(gl_FragCoord.xy), 0).rgb; }  // exactly this pixel
