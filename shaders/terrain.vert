#version 450 core
// A terrain patch of the quadtree LOD (render/terrain_lod.h): a grid of quads over the heightmap,
// heights fetched here, geomorphed along y toward the next coarser level with the distance.
layout(location = 0) in vec2 grid;  // vertex coordinates in the patch, in quads
uniform sampler2D heightmap;         // metres, one texel per sample
uniform vec2 map_size;               // texels
uniform float texel_size;            // metres
uniform vec2 patch_origin;           // texels
uniform float quad_texels;           // texels per quad at this patch's level
uniform vec2 morph;                  // morph start and end distance of this level (metres)
uniform vec3 camera_position;
uniform mat4 view_projection;
out vec3 world;
out vec2 map_uv;

float heightAt(vec2 t) { return texelFetch(heightmap, clamp(ivec2(t), ivec2(0), ivec2(map_size) - 1), 0).r; }

void main() {
  vec2 t = min(patch_origin + grid * quad_texels, map_size - 1.0);
  float h = heightAt(t);
  vec3 w = vec3((t.x - 0.5 * (map_size.x - 1.0)) * texel_size, h, (t.y - 0.5 * (map_size.y - 1.0)) * texel_size);
  float k = clamp((distance(camera_position, w) - morph.x) / (morph.y - morph.x), 0.0, 1.0);
  // Odd vertices lie on an edge or on the anti-diagonal of the coarser grid's quad: there its
  // height is the mean of that edge's ends (triangles split as (0,1)-(1,0), as the index buffer).
  vec2 odd = mod(grid, 2.0);
  float q = quad_texels;
  float coarse = h;
  if (odd.x > 0.5 && odd.y < 0.5) coarse = 0.5 * (heightAt(t - vec2(q, 0.0)) + heightAt(t + vec2(q, 0.0)));
  else if (odd.x < 0.5 && odd.y > 0.5) coarse = 0.5 * (heightAt(t - vec2(0.0, q)) + heightAt(t + vec2(0.0, q)));
  else if (odd.x > 0.5 && odd.y > 0.5) coarse = 0.5 * (heightAt(t + vec2(-q, q)) + heightAt(t + vec2(q, -q)));
  w.y = mix(h, coarse, k);
  world = w;
  map_uv = (t + 0.5) / map_size;
  gl_Position = view_projection * vec4(w, 1.0);
}
