// icosphere — geodesic unit spheres from an icosahedron, for sky domes and for other engines.
//
// Two constructions:
//  - recursive: every triangle is split into four, new vertices pushed to the sphere, `level`
//    times (0..8; the report's sky domes, chapter 4.2.1).
//    Before seam duplication V = 10·4^level + 2 vertices and F = 20·4^level triangles.
//  - frequency: each icosahedron face is divided into N² triangles on a planar barycentric grid
//    whose points are projected to the sphere (a class I geodesic polyhedron, any N >= 1).
//    Before seam duplication V = 10·N² + 2 and F = 20·N².
// Units and frame: a unit sphere (|p| = 1), right-handed, Y up, counter-clockwise triangles seen
// from outside; normals equal positions.
// UVs are equirectangular: u = 0.5 + atan2(-z, x) / 2π (u grows to the right seen from outside,
// the seam is the half-plane x < 0, z = 0, at u = 0 and 1), v = acos(y) / π (0 at the north pole,
// glTF's top-left origin). Triangles across the seam get duplicated vertices with u + 1; each
// triangle at a pole gets its own pole vertex with the mean u of its other two vertices.
// Tangents point along +u (east), w = +1: bitangent = cross(normal, tangent) points north, toward
// decreasing v, which is +Y of an OpenGL-convention (glTF) normal map.
// Output: .drc (Draco; POSITION, NORMAL, TEX_COORD, GENERIC = tangent xyzw) and .glb (glTF 2.0,
// KHR_draco_mesh_compression by default, or uncompressed).
// Source: the report in shared/seed, 4.2.1; geodesic frequency notation after Kenner,
// "Geodesic Math and How to Use It" (1976).
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include "dusk/gen/registry.h"
#include "dusk/mesh.h"

namespace dusk::gen {

enum class IcosphereMethod { kRecursive, kFrequency };

// The sphere with shared vertices: positions (= normals) and indices only.
// `n` is the level (recursive, 0..8) or the frequency (frequency, >= 1).
Mesh icosphereShared(IcosphereMethod method, int n);
// The full mesh: seams and poles duplicated, normals, UVs, tangents.
Mesh icosphereMesh(IcosphereMethod method, int n);

Generator icosphereGenerator();

}  // namespace dusk::gen
