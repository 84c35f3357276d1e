#include "dusk/io/draco_io.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <fmt/format.h>

#include "dusk/error.h"

namespace dusk::io {
namespace {

template <typename Vec>
int addAttribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type, const std::vector<Vec>& values) {
  if (values.empty()) return -1;
  constexpr int kComponents = Vec::length();
  draco::GeometryAttribute ga;
  ga.Init(type, nullptr, kComponents, draco::DT_FLOAT32, false, sizeof(float) * kComponents, 0);
  int id = mesh.AddAttribute(ga, true, static_cast<uint32_t>(values.size()));
  draco::PointAttribute* attr = mesh.attribute(id);
  for (size_t i = 0; i < values.size(); ++i) {
    attr->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), &values[i][0]);
  }
  return static_cast<int>(attr->unique_id());
}

const char* typeName(draco::GeometryAttribute::Type type) {
  switch (type) {
    case draco::GeometryAttribute::POSITION:
      return "POSITION";
    case draco::GeometryAttribute::NORMAL:
      return "NORMAL";
    case draco::GeometryAttribute::COLOR:
      return "COLOR";
    case draco::GeometryAttribute::TEX_COORD:
      return "TEX_COORD";
    case draco::GeometryAttribute::GENERIC:
      return "GENERIC";
    default:
      return "OTHER";
  }
}

const char* dataTypeName(draco::DataType t) {
  switch (t) {
    case draco::DT_INT8: return "int8";
    case draco::DT_UINT8: return "uint8";
    case draco::DT_INT16: return "int16";
    case draco::DT_UINT16: return "uint16";
    case draco::DT_INT32: return "int32";
    case draco::DT_UINT32: return "uint32";
    case draco::DT_FLOAT32: return "float32";
    case draco::DT_FLOAT64: return "float64";
    default: return "other";
  }
}

template <typename Vec>
void readAttribute(const draco::Mesh& mesh, const draco::PointAttribute* attr, std::vector<Vec>& out) {
  out.resize(mesh.num_points());
  for (uint32_t i = 0; i < mesh.num_points(); ++i) {
    attr->ConvertValue<float>(attr->mapped_index(draco::PointIndex(i)), Vec::length(), &out[i][0]);
  }
}

}  // namespace

DracoEncoded encodeDraco(const Mesh& mesh, const DracoOptions& options) {
  draco::Mesh dm;
  dm.set_num_points(static_cast<uint32_t>(mesh.vertexCount()));
  DracoEncoded out;
  out.position_id = addAttribute(dm, draco::GeometryAttribute::POSITION, mesh.positions);
  out.normal_id = addAttribute(dm, draco::GeometryAttribute::NORMAL, mesh.normals);
  out.uv_id = addAttribute(dm, draco::GeometryAttribute::TEX_COORD, mesh.uvs);
  out.tangent_id = addAttribute(dm, draco::GeometryAttribute::GENERIC, mesh.tangents);
  dm.SetNumFaces(mesh.triangleCount());
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(mesh.indices[f * 3 + k]);
    dm.SetFace(draco::FaceIndex(static_cast<uint32_t>(f)), face);
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, options.position_bits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, options.normal_bits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, options.uv_bits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::GENERIC, options.generic_bits);
  int speed = 10 - options.compression_level;
  encoder.SetSpeedOptions(speed, speed);
  encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
  draco::EncoderBuffer buffer;
  draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) throw runtimeError(fmt::format("Draco encoding failed: {}", status.error_msg_string()));
  out.bytes.assign(buffer.data(), buffer.size());
  return out;
}

DecodedMesh decodeDraco(std::string_view bytes, const std::string& what) {
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  draco::Decoder decoder;
  auto result = decoder.DecodeMeshFromBuffer(&buffer);
  if (!result.ok()) {
    throw runtimeError(fmt::format("{}: not a valid Draco mesh: {}", what, result.status().error_msg_string()));
  }
  std::unique_ptr<draco::Mesh> dm = std::move(result).value();
  DecodedMesh out;
  for (int i = 0; i < dm->num_attributes(); ++i) {
    const draco::PointAttribute* a = dm->attribute(i);
    out.attributes.push_back({typeName(a->attribute_type()), static_cast<int>(a->unique_id()),
                              a->num_components(), dataTypeName(a->data_type())});
    if (a->attribute_type() == draco::GeometryAttribute::POSITION && a->num_components() == 3) {
      readAttribute(*dm, a, out.mesh.positions);
    } else if (a->attribute_type() == draco::GeometryAttribute::NORMAL && a->num_components() == 3) {
      readAttribute(*dm, a, out.mesh.normals);
    } else if (a->attribute_type() == draco::GeometryAttribute::TEX_COORD && a->num_components() == 2) {
      readAttribute(*dm, a, out.mesh.uvs);
    } else if (a->attribute_type() == draco::GeometryAttribute::GENERIC && a->num_components() == 4) {
      readAttribute(*dm, a, out.mesh.tangents);
    }
  }
  out.mesh.indices.reserve(dm->num_faces() * 3);
  for (uint32_t f = 0; f < dm->num_faces(); ++f) {
    const auto& face = dm->face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) out.mesh.indices.push_back(face[k].value());
  }
  return out;
}

}  // namespace dusk::io
