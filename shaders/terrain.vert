#version 450 core
// A terrain patch of the quadtree LOD (render/terrain_lod.h): a grid of quads over the heightmap,
// heights fetched here, geomorphed along y with the distance d from the camera.
//
// The height of a vertex depends on its position and d only, never on the level of the patch
// that draws it: d falls in the band of level m (range(m - 1) < d <= range(m), at least the
// patch's level), and the height blends from the level-m mesh's height there to the level-(m+1)
// mesh's over the band's last 30%. So when a patch is replaced by its four children (or they by
// it), the shared vertices keep their heights and the new ones start on the old surface: no pop.
#include "common/terrain.glsl"
layout(location = 0) in vec3 grid;  // vertex coordinates in the patch, in quads; z = 1: skirt
uniform vec2 patch_origin;           // texels
uniform float quad_texels;           // texels per quad at this patch's level
uniform int level;                   // this patch's level
uniform int top_level;               // the coarsest level
uniform float lod_distance;          // range(m) = lod_distance · 2^m metres
uniform vec3 camera_position;
uniform mat4 view_projection;
uniform vec4 clip_plane;             // kept where dot((world, 1), clip_plane) >= 0 (the water's reflection)
out vec3 world;
out vec2 map_uv;

void main() {
  vec2 t = min(patch_origin + grid.xy * quad_texels, map_size - 1.0);
  float h = heightAt(t);
  vec2 xz = worldOf(t);
  vec3 w = vec3(xz.x, h, xz.y);
  float d = distance(camera_position, w);
  int m = level;
  float range = lod_distance * exp2(float(m));
  while (m < min(level + 1, top_level) && d > range) {
    ++m;
    range *= 2.0;
  }
  float s = quad_texels * exp2(float(m - level));
  float k = m < top_level ? clamp((d - 0.7 * range) / (0.3 * range), 0.0, 1.0) : 0.0;  // 1 beyond the band
  float fine = m == level ? h : meshHeight(t, s);
  w.y = k > 0.0 ? mix(fine, meshHeight(t, 2.0 * s), k) : fine;
  // The skirt hangs a quad's width below the patch border (deeper than any mismatch there); not
  // within a quad of the heightmap's own edge, where it would show beyond the terrain.
  bool near_edge = any(lessThanEqual(t, vec2(quad_texels))) || any(greaterThanEqual(t, map_size - 1.0 - quad_texels));
  if (grid.z > 0.5 && !near_edge) w.y -= quad_texels * texel_size;
  world = w;
  map_uv = (t + 0.5) / map_size;
  gl_ClipDistance[0] = dot(vec4(w, 1.0), clip_plane);
  gl_Position = view_projection * vec4(w, 1.0);
}
