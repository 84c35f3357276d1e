#version 450 core
// Grass objects (render/scene/grass.h): one instance per star object, wrapped into the box around
// the camera, stood on the terrain mesh, collapsed off the grass band, waved by the wind.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "common/terrain.glsl"
layout(location = 0) in vec4 corner;  // x, v (0 root .. 1 tip), z, u: a quad corner of the star
layout(location = 1) in vec4 place;   // base x, base z (metres, in [0, box)), turn (radians), border threshold
layout(location = 2) in vec4 look;    // variant, height scale, tint, unused
uniform sampler2D normal_map;
uniform mat4 view_projection;
uniform vec2 box_center;              // metres (x, z)
uniform vec2 box_forward;             // the horizontal view direction (unit; 0 looking straight down)
uniform float box;                    // metres
uniform float mesh_stride;            // texels per quad of the finest terrain level
uniform vec2 blade_size;              // width, height (metres)
uniform vec2 height_band;             // metres: grass between these heights
uniform float min_normal_y;           // cos(max slope)
uniform float fade_band;              // metres inside the border where grass thins out
uniform vec3 waving;                  // sway (m), gust (m), gust length (m)
uniform vec2 wind_direction;          // unit (x, z)
uniform vec2 phases;                  // cycles: sway, gust fronts
uniform float variants;
out vec3 world;
out vec2 uv;
out vec3 normal;
out float tint;

void main() {
  // The report's wrap: whole steps of the box toward its centre.
  vec2 center = place.xy + box * ceil((box_center - place.xy) / box - 0.5);
  vec2 tc = texelOf(center);
  vec3 n = worldNormal(textureLod(normal_map, (tc + 0.5) / map_size, 0.0).xyz);
  float hc = meshHeight(tc, mesh_stride);
  // Toward the border each object shrinks away, from its own random start within the fade band:
  // the grass thins and lowers into the terrain, no edge. The box's back border runs through (or
  // near) the eye and is never seen: along an axis the view follows, its band narrows to nothing.
  float fade = 1.0;
  for (int k = 0; k < 2; ++k) {
    float s = box_forward[k] < 0.0 ? -1.0 : 1.0;
    float front = (box_center[k] + s * 0.5 * box - center[k]) * s, back = (center[k] - box_center[k] + s * 0.5 * box) * s;
    float back_band = fade_band * (1.0 - abs(box_forward[k]));
    fade = min(fade, clamp((front - place.w * fade_band) / (0.5 * fade_band), 0.0, 1.0));
    if (back_band > 1e-3) fade = min(fade, clamp((back - place.w * back_band) / (0.5 * back_band), 0.0, 1.0));
  }
  bool keep = onMap(tc) && hc > height_band.x && hc < height_band.y && n.y > min_normal_y && fade > 0.0;
  if (!keep) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // collapsed: outside the clip volume
    return;
  }
  float scale = look.y * fade;
  float c = cos(place.z), s = sin(place.z);
  vec2 local = blade_size.x * scale * vec2(c * corner.x - s * corner.z, s * corner.x + c * corner.z);
  vec2 xz = center + local;
  float y = meshHeight(clamp(texelOf(xz), vec2(0.0), map_size - 1.0), mesh_stride) + corner.y * blade_size.y * scale;
  if (corner.y > 0.5) {
    // Local chaos: the phase from the centre, so neighbours sway nearly together.
    float chaos = dot(center, vec2(0.37, 0.23)) + 0.5 * sin(dot(center, vec2(0.11, -0.17)));
    float sway = waving.x * (0.35 + 0.65 * cos(6.2831853 * phases.x + chaos));
    float front = fract(dot(center, wind_direction) / waving.z - phases.y);
    float gust = waving.y * pow(sin(3.14159265 * front), 8.0);
    xz += wind_direction * (sway + gust) * scale;
  }
  world = vec3(xz.x, y, xz.y);
  // Variant columns side by side; the texture's first row is the tips.
  uv = vec2((look.x + mix(0.02, 0.98, corner.w)) / variants, 1.0 - corner.y);
  normal = n;
  tint = look.z;
  gl_Position = view_projection * vec4(world, 1.0);
}
