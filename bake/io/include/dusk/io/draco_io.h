// Draco (.drc) mesh encoding and decoding (Google's draco library).
//
// Attributes: POSITION (float3), NORMAL (float3), TEX_COORD (float2), GENERIC (float4 tangent),
// each only when the mesh has it. Quantization bits per attribute as in DracoOptions; the
// encoder is Edgebreaker at the given compression level. Encoding is deterministic.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dusk/mesh.h"

namespace dusk::io {

struct DracoOptions {
  int position_bits = 14;
  int normal_bits = 10;
  int uv_bits = 12;
  int generic_bits = 10;
  int compression_level = 7;  // 0..10
};

struct DracoEncoded {
  std::string bytes;
  // Draco unique attribute ids (for KHR_draco_mesh_compression), -1 when absent.
  int position_id = -1;
  int normal_id = -1;
  int uv_id = -1;
  int tangent_id = -1;
};

DracoEncoded encodeDraco(const Mesh& mesh, const DracoOptions& options);

struct DracoAttributeInfo {
  std::string type;  // POSITION, NORMAL, COLOR, TEX_COORD, GENERIC
  int unique_id = 0;
  int components = 0;
  std::string data_type;  // float32, uint8, ...
};

struct DecodedMesh {
  Mesh mesh;  // positions, normals, uvs, tangents (from GENERIC with 4 components), indices
  std::vector<DracoAttributeInfo> attributes;
};

// Decodes a Draco mesh; a runtime Error naming `what` when the data is not a valid Draco mesh.
DecodedMesh decodeDraco(std::string_view bytes, const std::string& what);

}  // namespace dusk::io
