// Geodesic spheres by subdivision of an icosahedron. See icosphere.h.
// References: the report in shared/seed (4.2.1); H. Kenner, "Geodesic Math and How to Use It", 1976.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/gen/icosphere.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/io/draco_io.h"
#include "dusk/io/gltf.h"

namespace dusk::gen {
namespace {

using DVec3 = glm::dvec3;

struct SharedSphere {
  std::vector<DVec3> positions;
  std::vector<std::array<uint32_t, 3>> faces;
};

SharedSphere icosahedron() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  SharedSphere s;
  s.positions = {{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
                 {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1},  {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  for (DVec3& p : s.positions) p = glm::normalize(p);
  s.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // Make every face counter-clockwise seen from outside.
  for (auto& f : s.faces) {
    DVec3 n = glm::cross(s.positions[f[1]] - s.positions[f[0]], s.positions[f[2]] - s.positions[f[0]]);
    if (glm::dot(n, s.positions[f[0]] + s.positions[f[1]] + s.positions[f[2]]) < 0) std::swap(f[1], f[2]);
  }
  return s;
}

SharedSphere recursive(int level) {
  SharedSphere s = icosahedron();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto mid = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      auto index = static_cast<uint32_t>(s.positions.size());
      s.positions.push_back(glm::normalize(s.positions[key.first] + s.positions[key.second]));
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<uint32_t, 3>> next;
    next.reserve(s.faces.size() * 4);
    for (const auto& [a, b, c] : s.faces) {
      uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.faces = std::move(next);
  }
  return s;
}

SharedSphere frequency(int n) {
  const SharedSphere base = icosahedron();
  SharedSphere s;
  // A grid point is identified by its icosahedron vertices and integer weights (sorted), so points
  // on shared edges and corners get one index and one bit-identical position.
  std::map<std::vector<std::pair<uint32_t, int>>, uint32_t> points;
  auto point = [&](const std::array<uint32_t, 3>& corners, int wa, int wb, int wc) {
    std::vector<std::pair<uint32_t, int>> key;
    const int w[3] = {wa, wb, wc};
    for (int k = 0; k < 3; ++k) {
      if (w[k] > 0) key.emplace_back(corners[k], w[k]);
    }
    std::sort(key.begin(), key.end());
    auto it = points.find(key);
    if (it != points.end()) return it->second;
    DVec3 p(0.0);
    for (const auto& [v, weight] : key) p += base.positions[v] * static_cast<double>(weight);
    auto index = static_cast<uint32_t>(s.positions.size());
    s.positions.push_back(glm::normalize(p / static_cast<double>(n)));
    points.emplace(std::move(key), index);
    return index;
  };
  for (const auto& face : base.faces) {
    auto at = [&](int i, int j) { return point(face, n - i - j, i, j); };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n - i; ++j) {
        s.faces.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j < n - 1) s.faces.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return s;
}

SharedSphere build(IcosphereMethod method, int n) {
  if (method == IcosphereMethod::kRecursive) {
    if (n < 0 || n > 8) throw runtimeError(fmt::format("icosphere: level {} is outside 0..8", n));
    return recursive(n);
  }
  if (n < 1) throw runtimeError(fmt::format("icosphere: frequency {} must be at least 1", n));
  return frequency(n);
}

double longitudeU(const DVec3& p) {
  double u = 0.5 + std::atan2(-p.z, p.x) / (2.0 * std::numbers::pi);
  return u >= 1.0 ? 0.0 : u;
}

}  // namespace

Mesh icosphereShared(IcosphereMethod method, int n) {
  SharedSphere s = build(method, n);
  Mesh mesh;
  for (const DVec3& p : s.positions) mesh.positions.emplace_back(p);
  mesh.normals = mesh.positions;
  for (const auto& f : s.faces) mesh.indices.insert(mesh.indices.end(), f.begin(), f.end());
  return mesh;
}

Mesh icosphereMesh(IcosphereMethod method, int n) {
  SharedSphere s = build(method, n);
  std::vector<double> us(s.positions.size());
  std::vector<bool> pole(s.positions.size());
  for (size_t i = 0; i < s.positions.size(); ++i) {
    const DVec3& p = s.positions[i];
    pole[i] = p.x * p.x + p.z * p.z < 1e-20;
    us[i] = longitudeU(p);
  }
  Mesh mesh;
  std::map<std::pair<uint32_t, bool>, uint32_t> remap;  // (original vertex, shifted by +1 in u)
  auto emit = [&](const DVec3& p, double u) {
    auto index = static_cast<uint32_t>(mesh.positions.size());
    double v = std::acos(std::clamp(p.y, -1.0, 1.0)) / std::numbers::pi;
    double lambda = 2.0 * std::numbers::pi * (u - 0.5);
    mesh.positions.emplace_back(p);
    mesh.normals.emplace_back(p);
    mesh.uvs.emplace_back(static_cast<float>(u), static_cast<float>(v));
    mesh.tangents.emplace_back(static_cast<float>(-std::sin(lambda)), 0.0f, static_cast<float>(-std::cos(lambda)), 1.0f);
    return index;
  };
  for (const auto& face : s.faces) {
    double lo = 2.0, hi = -1.0;
    for (uint32_t v : face) {
      if (!pole[v]) {
        lo = std::min(lo, us[v]);
        hi = std::max(hi, us[v]);
      }
    }
    bool crosses = hi - lo > 0.5;
    std::array<uint32_t, 3> out{};
    double u_sum = 0.0;
    int u_count = 0;
    for (int k = 0; k < 3; ++k) {
      uint32_t v = face[k];
      if (pole[v]) continue;
      bool shift = crosses && us[v] < 0.5;
      double u = us[v] + (shift ? 1.0 : 0.0);
      u_sum += u;
      ++u_count;
      auto [it, inserted] = remap.try_emplace({v, shift}, 0);
      if (inserted) it->second = emit(s.positions[v], u);
      out[k] = it->second;
    }
    for (int k = 0; k < 3; ++k) {
      if (pole[face[k]]) out[k] = emit(s.positions[face[k]], u_count ? u_sum / u_count : 0.5);
    }
    mesh.indices.insert(mesh.indices.end(), out.begin(), out.end());
  }
  return mesh;
}

namespace {

struct IcosphereRecipe {
  std::string method = "recursive";
  int level = 4, frequency = 16;
  std::string glb = "draco";
  io::DracoOptions draco;
};

const Schema<IcosphereRecipe>& icosphereSchema() {
  using R = IcosphereRecipe;
  static const Schema<R> schema =
      Schema<R>()
          .choice("method", &R::method, {"recursive", "frequency"}, "recursive: split each triangle in four, `level` times; frequency: N² triangles per icosahedron face")
          .integer("level", &R::level, 0, 8, "", "subdivision level for method recursive: V = 10·4^level + 2, F = 20·4^level before seam duplication")
          .integer("frequency", &R::frequency, 1, 512, "", "frequency N for method frequency: V = 10·N² + 2, F = 20·N² before seam duplication")
          .choice("glb", &R::glb, {"draco", "uncompressed"}, "payload of the .glb: draco (KHR_draco_mesh_compression) or uncompressed")
          .integer("position_bits", [](auto& r) -> auto& { return r.draco.position_bits; }, 8, 30, "bits", "Draco quantization of positions")
          .integer("normal_bits", [](auto& r) -> auto& { return r.draco.normal_bits; }, 4, 30, "bits", "Draco quantization of normals")
          .integer("uv_bits", [](auto& r) -> auto& { return r.draco.uv_bits; }, 4, 30, "bits", "Draco quantization of UVs")
          .integer("tangent_bits", [](auto& r) -> auto& { return r.draco.generic_bits; }, 4, 30, "bits", "Draco quantization of tangents")
          .integer("compression_level", [](auto& r) -> auto& { return r.draco.compression_level; }, 0, 10, "",
                   "Draco compression level (0 fastest, 10 smallest)");
  return schema;
}

}  // namespace

Generator icosphereGenerator() {
  Generator g;
  g.name = "icosphere";
  g.version = 1;
  g.summary = "Geodesic unit sphere (sky domes; meshes for other engines) as Draco .drc and glTF .glb.";
  g.params = icosphereSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"drc", "glb"}; };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    bool recursive_method = p["method"] == "recursive";
    const char* unused = recursive_method ? "frequency" : "level";
    if (map.has(unused)) {
      throw map.error(unused, fmt::format("applies only to method {}; this asset uses method {}",
                                          recursive_method ? "frequency" : "recursive", p["method"].get<std::string>()));
    }
    p.erase(unused);
  };
  g.generate = [](const Params& j, const GenerateContext&, ArtifactSink& sink) {
    const IcosphereRecipe r = icosphereSchema().decode(j);
    const bool recursive_method = r.method == "recursive";
    const int n = recursive_method ? r.level : r.frequency;
    Mesh mesh = icosphereMesh(recursive_method ? IcosphereMethod::kRecursive : IcosphereMethod::kFrequency, n);
    writeFile(sink.file("drc"), io::encodeDraco(mesh, r.draco).bytes);
    io::GlbOptions glb;
    glb.draco = r.glb == "draco";
    glb.draco_options = r.draco;
    glb.name = recursive_method ? fmt::format("icosphere_l{}", n) : fmt::format("icosphere_f{}", n);
    writeFile(sink.file("glb"), io::encodeGlb(mesh, glb));
  };
  g.exportName = [](const Params& p) {
    return p["method"] == "recursive" ? fmt::format("icosphere_l{}", p["level"].get<int>())
                                      : fmt::format("icosphere_f{}", p["frequency"].get<int>());
  };
  return g;
}

}  // namespace dusk::gen
