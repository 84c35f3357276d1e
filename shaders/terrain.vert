#version 450 core
// The terrain grid (positions in metres, Y up) and its heightmap UVs.
layout(location = 0) in vec3 position;
layout(location = 2) in vec2 uv;
uniform mat4 view_projection;
out vec3 world;
out vec2 map_uv;
void main() {
  world = position;
  map_uv = uv;
  gl_Position = view_projection * vec4(position, 1.0);
}
