// The terrain's heightmap as the LOD mesh sees it (texel (i, j) at world
// x = (i - (map_size.x - 1) / 2) texel_size, z likewise), for the terrain and what stands on it.
uniform sampler2D heightmap;  // metres, one texel per sample
uniform vec2 map_size;        // texels
uniform float texel_size;     // metres

float heightAt(vec2 t) { return texelFetch(heightmap, clamp(ivec2(t), ivec2(0), ivec2(map_size) - 1), 0).r; }

// The height of the mesh with quads of s texels at texel position t: the heightmap at the cell's
// corners over its two triangles (split (0,1)-(1,0), as the terrain's index buffer).
float meshHeight(vec2 t, float s) {
  vec2 c = floor(t / s) * s;
  vec2 f = (t - c) / s;
  float h00 = heightAt(c), h10 = heightAt(c + vec2(s, 0.0)), h01 = heightAt(c + vec2(0.0, s)), h11 = heightAt(c + vec2(s));
  if (f.x + f.y <= 1.0) return h00 + f.x * (h10 - h00) + f.y * (h01 - h00);
  return h11 + (1.0 - f.x) * (h01 - h11) + (1.0 - f.y) * (h10 - h11);
}

vec2 texelOf(vec2 world_xz) { return world_xz / texel_size + 0.5 * (map_size - 1.0); }
vec2 worldOf(vec2 texel) { return (texel - 0.5 * (map_size - 1.0)) * texel_size; }
bool onMap(vec2 t) { return all(greaterThanEqual(t, vec2(0.0))) && all(lessThanEqual(t, map_size - 1.0)); }

// Normal-map texels (x east, y north, z up: signed tangent space) as world normals (Y up).
vec3 worldNormal(vec3 t) { return normalize(vec3(t.x, t.z, -t.y)); }
