// Canonical recipes and keys: stable across runs and across key order in the YAML.
#include <gtest/gtest.h>

#include "dusk/bake/scene.h"
#include "dusk/hash.h"

namespace dusk::store {

using namespace dusk::bake;
using namespace dusk::gen;
namespace {

BakeScene sceneOf(std::string_view text) { return readBakeScene(loadConfigString(text, "scene.yaml")); }

TEST(Recipe, CanonicalFormSortsKeysAndFormatsNumbers) {
  Recipe r;
  r.generator = "clouds";
  r.generator_version = 2;
  r.params = {{"size", 128}, {"frequency", 4.0}, {"amplitude", 0.1}, {"name", "a"}, {"tile", true}};
  EXPECT_EQ(r.canonical(),
            R"({"generator":"clouds","params":{"amplitude":0.1,"frequency":4.0,"name":"a","size":128,"tile":true},"version":2})");
  EXPECT_EQ(r.key(), hashBytes(r.canonical()).hex());
  EXPECT_EQ(r.key().size(), 32u);
}

TEST(Recipe, KeyIgnoresYamlKeyOrderAndSpelling) {
  BakeScene a = sceneOf("seed: 3\nbake:\n  s:\n    generator: icosphere\n    level: 3\n    glb: uncompressed\n");
  BakeScene b = sceneOf("bake:\n  s: {glb: uncompressed, level: +3, generator: icosphere}\nseed: 3\n");
  ASSERT_EQ(a.assets.size(), 1u);
  ASSERT_EQ(b.assets.size(), 1u);
  EXPECT_EQ(a.assets[0].recipe.canonical(), b.assets[0].recipe.canonical());
  EXPECT_EQ(a.assets[0].recipe.key(), b.assets[0].recipe.key());
}

TEST(Recipe, DefaultsAreExplicitInTheRecipe) {
  // Spelling out a default gives the same key as leaving it out.
  BakeScene a = sceneOf("bake:\n  icosphere: {}\n");
  BakeScene b = sceneOf("bake:\n  icosphere: {method: recursive, level: 4, compression_level: 7}\n");
  EXPECT_EQ(a.assets[0].recipe.key(), b.assets[0].recipe.key());
}

TEST(Recipe, AnyParameterChangesTheKey) {
  std::string base = sceneOf("bake:\n  icosphere: {}\n").assets[0].recipe.key();
  for (const char* change : {"level: 5", "glb: uncompressed", "position_bits: 16", "compression_level: 3"}) {
    std::string key = sceneOf(std::string("bake:\n  icosphere: {") + change + "}\n").assets[0].recipe.key();
    EXPECT_NE(key, base) << change;
  }
  Recipe r = sceneOf("bake:\n  icosphere: {}\n").assets[0].recipe;
  r.generator_version += 1;
  EXPECT_NE(r.key(), base);
}

TEST(Recipe, KeyIsStableAcrossRunsAndMachines) {
  // This recipe's canonical text is fixed by the format above; its XXH3-128 is a property of
  // the hash function, the same on every machine and every run. If this changes, every cache
  // in the wild is invalidated: bump the generator version instead of changing the format.
  Recipe r;
  r.generator = "icosphere";
  r.generator_version = 1;
  r.params = {{"level", 5}};
  EXPECT_EQ(r.canonical(), R"({"generator":"icosphere","params":{"level":5},"version":1})");
  EXPECT_EQ(hashBytes("").hex(), "99aa06d3014798d86001c324468d497f");  // XXH3-128 of nothing (xxhash's test vector)
  EXPECT_EQ(r.key(), hashBytes(R"({"generator":"icosphere","params":{"level":5},"version":1})").hex());
}

}  // namespace
}  // namespace dusk::store
