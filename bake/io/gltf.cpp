// glTF 2.0 binary (.glb) files; see gltf.h. The Khronos glTF 2.0 specification and its
// KHR_draco_mesh_compression extension.
#include "dusk/io/gltf.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstring>

#include <glm/common.hpp>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/version.h"

namespace dusk::io {
namespace {

using nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;     // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;    // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;     // "BIN\0"
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;

void appendU32(std::string& out, uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

uint32_t readU32(std::string_view s, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void padTo4(std::string& s, char fill) {
  while (s.size() % 4) s.push_back(fill);
}

json vec3(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

std::string assemble(const json& gltf, std::string bin) {
  std::string text = gltf.dump();
  padTo4(text, ' ');
  padTo4(bin, '\0');
  std::string out;
  uint32_t total = 12 + 8 + static_cast<uint32_t>(text.size()) + (bin.empty() ? 0 : 8 + static_cast<uint32_t>(bin.size()));
  appendU32(out, kGlbMagic);
  appendU32(out, 2);
  appendU32(out, total);
  appendU32(out, static_cast<uint32_t>(text.size()));
  appendU32(out, kChunkJson);
  out += text;
  if (!bin.empty()) {
    appendU32(out, static_cast<uint32_t>(bin.size()));
    appendU32(out, kChunkBin);
    out += bin;
  }
  return out;
}

template <typename T>
void appendData(std::string& bin, const std::vector<T>& values) {
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

}  // namespace

std::string encodeGlb(const Mesh& mesh, const GlbOptions& options) {
  json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", fmt::format("dusk {}", kVersion)}};
  gltf["scene"] = 0;
  gltf["scenes"] = json::array({{{"nodes", json::array({0})}}});
  gltf["nodes"] = json::array({{{"mesh", 0}, {"name", options.name}}});
  json accessors = json::array();
  json buffer_views = json::array();
  json attributes = json::object();
  json primitive = {{"mode", 4}};
  std::string bin;

  bool small = mesh.vertexCount() <= 65535;
  auto accessor = [&](const char* type, size_t count, int component, int view) {
    json a = {{"componentType", component}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    accessors.push_back(a);
    return static_cast<int>(accessors.size() - 1);
  };

  if (options.draco) {
    DracoEncoded enc = encodeDraco(mesh, options.draco_options);
    DecodedMesh decoded = decodeDraco(enc.bytes, "the Draco payload just encoded");
    const Mesh& m = decoded.mesh;
    json draco_attributes = json::object();
    auto add = [&](const char* name, const char* type, size_t count, int id) {
      if (id < 0) return;
      attributes[name] = accessor(type, count, kFloat, -1);
      draco_attributes[name] = id;
    };
    add("POSITION", "VEC3", m.positions.size(), enc.position_id);
    add("NORMAL", "VEC3", m.normals.size(), enc.normal_id);
    add("TEXCOORD_0", "VEC2", m.uvs.size(), enc.uv_id);
    add("TANGENT", "VEC4", m.tangents.size(), enc.tangent_id);
    Bounds b = computeBounds(m.positions);
    accessors[attributes["POSITION"].get<int>()]["min"] = vec3(b.min);
    accessors[attributes["POSITION"].get<int>()]["max"] = vec3(b.max);
    primitive["indices"] = accessor("SCALAR", m.indices.size(), m.positions.size() <= 65535 ? kUnsignedShort : kUnsignedInt, -1);
    bin = enc.bytes;
    buffer_views.push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", enc.bytes.size()}});
    primitive["extensions"] = {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", draco_attributes}}}};
    gltf["extensionsUsed"] = json::array({"KHR_draco_mesh_compression"});
    gltf["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
  } else {
    auto view = [&](size_t offset, size_t length, int target) {
      buffer_views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
      return static_cast<int>(buffer_views.size() - 1);
    };
    auto add = [&](const char* name, const char* type, const auto& values) {
      if (values.empty()) return;
      size_t offset = bin.size();
      appendData(bin, values);
      attributes[name] = accessor(type, values.size(), kFloat, view(offset, bin.size() - offset, 34962));
    };
    add("POSITION", "VEC3", mesh.positions);
    add("NORMAL", "VEC3", mesh.normals);
    add("TEXCOORD_0", "VEC2", mesh.uvs);
    add("TANGENT", "VEC4", mesh.tangents);
    Bounds b = computeBounds(mesh.positions);
    accessors[attributes["POSITION"].get<int>()]["min"] = vec3(b.min);
    accessors[attributes["POSITION"].get<int>()]["max"] = vec3(b.max);
    size_t offset = bin.size();
    if (small) {
      std::vector<uint16_t> idx(mesh.indices.begin(), mesh.indices.end());
      appendData(bin, idx);
    } else {
      appendData(bin, mesh.indices);
    }
    int v = view(offset, bin.size() - offset, 34963);
    padTo4(bin, '\0');
    primitive["indices"] = accessor("SCALAR", mesh.indices.size(), small ? kUnsignedShort : kUnsignedInt, v);
  }
  primitive["attributes"] = attributes;
  gltf["meshes"] = json::array({{{"name", options.name}, {"primitives", json::array({primitive})}}});
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = buffer_views;
  std::string padded = bin;
  padTo4(padded, '\0');
  gltf["buffers"] = json::array({{{"byteLength", padded.size()}}});
  return assemble(gltf, std::move(padded));
}

MeshFileInfo inspectDraco(std::string_view bytes, const std::string& what) {
  DecodedMesh d = decodeDraco(bytes, what);
  MeshFileInfo info;
  info.format = "draco";
  info.compression = "draco";
  info.vertices = d.mesh.positions.size();
  info.faces = d.mesh.indices.size() / 3;
  for (const DracoAttributeInfo& a : d.attributes) {
    info.attributes.push_back(fmt::format("{} {}x{} (id {})", a.type, a.data_type, a.components, a.unique_id));
  }
  info.bounds = computeBounds(d.mesh.positions);
  return info;
}

MeshFileInfo inspectGlb(std::string_view bytes, const std::string& what) {
  auto bad = [&](const std::string& why) { return runtimeError(fmt::format("{}: not a valid .glb: {}", what, why)); };
  if (bytes.size() < 20 || readU32(bytes, 0) != kGlbMagic) throw bad("missing glTF header");
  if (readU32(bytes, 4) != 2) throw bad(fmt::format("container version {} (expected 2)", readU32(bytes, 4)));
  if (readU32(bytes, 8) != bytes.size()) throw bad("header length does not match the file size");
  uint32_t json_length = readU32(bytes, 12);
  if (readU32(bytes, 16) != kChunkJson || 20 + size_t{json_length} > bytes.size()) throw bad("first chunk is not JSON");
  json gltf;
  try {
    gltf = json::parse(bytes.substr(20, json_length));
  } catch (const json::exception& e) {
    throw bad(e.what());
  }
  std::string_view bin;
  size_t bin_at = 20 + size_t{json_length};
  if (bin_at + 8 <= bytes.size() && readU32(bytes, bin_at + 4) == kChunkBin) {
    bin = bytes.substr(bin_at + 8, readU32(bytes, bin_at));
  }
  MeshFileInfo info;
  info.format = "glb";
  info.compression = "none";
  bool first = true;
  try {
    for (const json& mesh : gltf.value("meshes", json::array())) {
      for (const json& prim : mesh.at("primitives")) {
        Bounds b;
        if (prim.contains("extensions") && prim["extensions"].contains("KHR_draco_mesh_compression")) {
          const json& ext = prim["extensions"]["KHR_draco_mesh_compression"];
          const json& view = gltf.at("bufferViews").at(ext.at("bufferView").get<size_t>());
          size_t off = view.value("byteOffset", size_t{0});
          size_t len = view.at("byteLength").get<size_t>();
          if (off + len > bin.size()) throw bad("Draco bufferView outside the BIN chunk");
          DecodedMesh d = decodeDraco(bin.substr(off, len), what);
          info.compression = "draco";
          info.vertices += d.mesh.positions.size();
          info.faces += d.mesh.indices.size() / 3;
          b = computeBounds(d.mesh.positions);
        } else {
          const json& pos = gltf.at("accessors").at(prim.at("attributes").at("POSITION").get<size_t>());
          info.vertices += pos.at("count").get<size_t>();
          size_t count = prim.contains("indices") ? gltf.at("accessors").at(prim["indices"].get<size_t>()).at("count").get<size_t>()
                                                  : pos.at("count").get<size_t>();
          info.faces += count / 3;
          b.min = {pos.at("min")[0].get<float>(), pos.at("min")[1].get<float>(), pos.at("min")[2].get<float>()};
          b.max = {pos.at("max")[0].get<float>(), pos.at("max")[1].get<float>(), pos.at("max")[2].get<float>()};
        }
        if (first) {
          for (const auto& [name, index] : prim.at("attributes").items()) {
            const json& a = gltf.at("accessors").at(index.get<size_t>());
            info.attributes.push_back(fmt::format("{} {} (componentType {})", name, a.at("type").get<std::string>(),
                                                  a.at("componentType").get<int>()));
          }
          info.bounds = b;
          first = false;
        } else {
          info.bounds.min = glm::min(info.bounds.min, b.min);
          info.bounds.max = glm::max(info.bounds.max, b.max);
        }
      }
    }
  } catch (const json::exception& e) {
    throw bad(e.what());
  }
  return info;
}

MeshFileInfo inspectMeshFile(const std::filesystem::path& path) {
  std::string bytes = readFile(path);
  if (path.extension() == ".glb") return inspectGlb(bytes, path.string());
  return inspectDraco(bytes, path.string());
}

}  // namespace dusk::io
