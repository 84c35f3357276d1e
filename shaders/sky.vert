#version 450 core
// The atmosphere dome: a unit geodesic sphere around the camera, drawn first at the far plane.
layout(location = 0) in vec3 position;
uniform mat4 rotation_projection;  // projection * the view's rotation (no translation)
out vec3 direction;
void main() {
  direction = position;
  vec4 p = rotation_projection * vec4(position, 1.0);
  gl_Position = p.xyww;
}
