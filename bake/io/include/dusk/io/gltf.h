// Binary glTF 2.0 (.glb) writing and mesh-file inspection.
//
// encodeGlb writes one scene, one node, one mesh with one triangle primitive: POSITION, NORMAL,
// TEXCOORD_0, TANGENT (each when present) and indices. With draco = true the primitive uses
// KHR_draco_mesh_compression (required extension): the accessors carry counts and the POSITION
// min/max of the data as decoded, and no bufferView. Otherwise the data is stored plainly
// (UNSIGNED_SHORT indices up to 65535 vertices, UNSIGNED_INT beyond).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dusk/io/draco_io.h"
#include "dusk/mesh.h"

namespace dusk::io {

struct GlbOptions {
  bool draco = true;
  DracoOptions draco_options;
  std::string name = "mesh";  // node and mesh name
};

std::string encodeGlb(const Mesh& mesh, const GlbOptions& options);

// What a .drc or .glb file holds, for `dusk info` and the interop tests.
struct MeshFileInfo {
  std::string format;       // "draco" or "glb"
  std::string compression;  // "draco" or "none"
  size_t vertices = 0;      // summed over primitives
  size_t faces = 0;
  std::vector<std::string> attributes;  // e.g. "POSITION float32x3"
  Bounds bounds;
};

// Reads and inspects a .drc or .glb; a runtime Error naming the file when it is not valid.
MeshFileInfo inspectMeshFile(const std::filesystem::path& path);
MeshFileInfo inspectGlb(std::string_view bytes, const std::string& what);
MeshFileInfo inspectDraco(std::string_view bytes, const std::string& what);

}  // namespace dusk::io
