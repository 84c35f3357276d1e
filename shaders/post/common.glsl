// What every post effect may read (bound by dusk when a shader declares it; render/post/stack.h):
// image0 the pass's input, image1 the effect's input, finalImage0 the previous frame's final
// image, depth the frame's depth (GL window depth of its pinhole sample), time (scene seconds),
// resolution (pixels) and near_far (the depth range, metres).
uniform sampler2D image0;
uniform sampler2D depth;
uniform vec2 resolution;
uniform vec2 near_far;
out vec4 fragment;

vec2 pixelUv() { return gl_FragCoord.xy / resolution; }
vec3 inputAt(vec2 uv) { return texture(image0, uv).rgb; }
vec3 inputHere() { return texelFetch(image0, ivec2(gl_FragCoord.xy), 0).rgb; }  // exactly this pixel

// The distance along the view axis (metres) at uv; the sky (depth 1) is at the far plane.
float distanceAt(vec2 uv) {
  float d = texture(depth, uv).r;
  return d >= 1.0 ? near_far.y : near_far.x * near_far.y / (near_far.y - d * (near_far.y - near_far.x));
}
