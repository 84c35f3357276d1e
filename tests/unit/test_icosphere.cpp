// The icosphere generator: counts, geometry, UVs, tangents, and its Draco/glTF files.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <set>

#include "dusk/atomic_file.h"
#include "dusk/gen/icosphere.h"
#include "dusk/io/draco_io.h"
#include "dusk/io/gltf.h"

namespace dusk::gen {

using namespace dusk::io;
namespace {

size_t edgeCount(const Mesh& m) {
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = m.indices[t + k];
      uint32_t b = m.indices[t + (k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return edges.size();
}

void expectOutwardUnitSphere(const Mesh& m) {
  for (const glm::vec3& p : m.positions) ASSERT_NEAR(glm::length(p), 1.0f, 1e-5f);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "triangle " << t / 3 << " faces inward";
  }
}

TEST(Icosphere, RecursiveCountsAndTopology) {
  for (int level = 0; level <= 5; ++level) {
    Mesh m = icosphereShared(IcosphereMethod::kRecursive, level);
    size_t pow4 = size_t(1) << (2 * level);
    EXPECT_EQ(m.vertexCount(), 10 * pow4 + 2) << level;
    EXPECT_EQ(m.triangleCount(), 20 * pow4) << level;
    EXPECT_EQ(m.vertexCount() - edgeCount(m) + m.triangleCount(), 2u) << "Euler characteristic, level " << level;
    expectOutwardUnitSphere(m);
  }
}

TEST(Icosphere, FrequencyCountsAndTopology) {
  for (int n : {1, 2, 3, 5, 16}) {
    Mesh m = icosphereShared(IcosphereMethod::kFrequency, n);
    EXPECT_EQ(m.vertexCount(), size_t(10 * n * n + 2)) << n;
    EXPECT_EQ(m.triangleCount(), size_t(20 * n * n)) << n;
    EXPECT_EQ(m.vertexCount() - edgeCount(m) + m.triangleCount(), 2u) << n;
    expectOutwardUnitSphere(m);
  }
  // Frequency 2^level and recursive level give the same vertex count.
  EXPECT_EQ(icosphereShared(IcosphereMethod::kFrequency, 8).vertexCount(),
            icosphereShared(IcosphereMethod::kRecursive, 3).vertexCount());
}

TEST(Icosphere, FullMeshHasNormalsUvsAndTangents) {
  Mesh m = icosphereMesh(IcosphereMethod::kRecursive, 3);
  EXPECT_EQ(m.triangleCount(), 20u * 64u);
  ASSERT_EQ(m.normals.size(), m.vertexCount());
  ASSERT_EQ(m.uvs.size(), m.vertexCount());
  ASSERT_EQ(m.tangents.size(), m.vertexCount());
  expectOutwardUnitSphere(m);
  for (size_t i = 0; i < m.vertexCount(); ++i) {
    const glm::vec3 p = m.positions[i];
    EXPECT_NEAR(glm::distance(m.normals[i], p), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::vec3(m.tangents[i]), m.normals[i]), 0.0f, 1e-4f);
    EXPECT_EQ(m.tangents[i].w, 1.0f);
    EXPECT_GE(m.uvs[i].x, 0.0f);
    // Seam triangles continue past u = 1 (sampled with REPEAT), by less than one triangle's width.
    EXPECT_LE(m.uvs[i].x, 1.1f);
    EXPECT_NEAR(m.uvs[i].y, std::acos(std::clamp(p.y, -1.0f, 1.0f)) / 3.14159265f, 1e-5f);
  }
  // No triangle spans the seam: its u range stays below half the texture.
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    float lo = 2, hi = -1;
    for (int k = 0; k < 3; ++k) {
      lo = std::min(lo, m.uvs[m.indices[t + k]].x);
      hi = std::max(hi, m.uvs[m.indices[t + k]].x);
    }
    EXPECT_LT(hi - lo, 0.5f) << "triangle " << t / 3;
  }
}

TEST(Icosphere, DracoAndGlbRoundTrip) {
  Mesh m = icosphereMesh(IcosphereMethod::kRecursive, 3);
  io::DracoEncoded drc = io::encodeDraco(m, {});
  io::DecodedMesh decoded = io::decodeDraco(drc.bytes, "test.drc");
  EXPECT_EQ(decoded.mesh.triangleCount(), m.triangleCount());
  EXPECT_EQ(decoded.mesh.vertexCount(), m.vertexCount());
  ASSERT_EQ(decoded.attributes.size(), 4u);
  EXPECT_EQ(decoded.mesh.tangents.size(), m.vertexCount());
  for (const glm::vec3& p : decoded.mesh.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-3f);
  EXPECT_EQ(io::encodeDraco(m, {}).bytes, drc.bytes);  // deterministic

  for (bool draco : {true, false}) {
    io::GlbOptions options;
    options.draco = draco;
    std::string glb = io::encodeGlb(m, options);
    io::MeshFileInfo info = io::inspectGlb(glb, "test.glb");
    EXPECT_EQ(info.compression, draco ? "draco" : "none");
    EXPECT_EQ(info.faces, m.triangleCount());
    EXPECT_EQ(info.vertices, m.vertexCount());
    EXPECT_EQ(info.attributes.size(), 4u);
    EXPECT_NEAR(info.bounds.max.y, 1.0f, 1e-3f);
    EXPECT_NEAR(info.bounds.min.x, -1.0f, 1e-3f);
  }
  EXPECT_THROW(io::inspectGlb("glTF but not really", "bad.glb"), Error);
  EXPECT_THROW(io::decodeDraco("DRACO garbage", "bad.drc"), Error);
}

TEST(Icosphere, GeneratorSchemaRejectsBadLevels) {
  ConfigDocument doc = loadConfigString("level: 9\n", "scene.yaml");
  const Generator* g = findGenerator("icosphere");
  ASSERT_NE(g, nullptr);
  EXPECT_THROW(readParams(*g, ConfigMap::root(doc)), Error);
  ConfigDocument ok = loadConfigString("level: 2\n", "scene.yaml");
  Params p = readParams(*g, ConfigMap::root(ok));
  EXPECT_EQ(p["level"], 2);
  EXPECT_FALSE(p.contains("frequency"));
  EXPECT_EQ(g->exportName(p), "icosphere_l2");
}

}  // namespace
}  // namespace dusk::gen
