#version 450 core
// Screen-space motion vectors (an AOV, as Nuke's VectorBlur reads them): each pixel's surface
// point (from the depth of the frame's pinhole sample; the sky as a direction, infinitely far)
// projected with the cameras of the next and the previous frame. Pixels, y up.
uniform sampler2D depth_texture;
uniform mat4 inverse_view_projection;
uniform mat4 next_view_projection;
uniform mat4 previous_view_projection;
uniform vec3 camera_position;
uniform vec2 viewport;
out vec4 motion;  // forward.u, forward.v, backward.u, backward.v

vec2 moved(mat4 m, vec4 world, vec2 ndc) {
  vec4 c = m * world;
  if (c.w <= 1e-6) return vec2(0.0);  // behind that camera
  return (c.xy / c.w - ndc) * 0.5 * viewport;
}

void main() {
  float d = texelFetch(depth_texture, ivec2(gl_FragCoord.xy), 0).r;
  vec2 ndc = gl_FragCoord.xy / viewport * 2.0 - 1.0;
  vec4 world;
  if (d >= 1.0) {
    vec4 far = inverse_view_projection * vec4(ndc, 1.0, 1.0);
    world = vec4(normalize(far.xyz / far.w - camera_position), 0.0);
  } else {
    world = inverse_view_projection * vec4(ndc, d * 2.0 - 1.0, 1.0);
    world /= world.w;
  }
  motion = vec4(moved(next_view_projection, world, ndc), moved(previous_view_projection, world, ndc));
}
