// The asset store: hit, miss, corrupt or missing files, --force, manifests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "dusk/atomic_file.h"
#include "dusk/bake/scene.h"
#include "dusk/bake/scheduler.h"
#include "dusk/hash.h"
#include "dusk/store/store.h"
#include "test_support.h"

namespace dusk::store {

using namespace dusk::bake;
using namespace dusk::gen;
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A generator that counts its runs and writes its parameters into two files.
struct CountingGenerator {
  int runs = 0;
  Generator generator() {
    Generator g;
    g.name = "counting";
    g.version = 3;
    g.outputs = [](const Params&) { return std::vector<std::string>{"txt", "bin"}; };
    g.generate = [this](const Params& p, const GenerateContext&, ArtifactSink& sink) {
      ++runs;
      writeFile(sink.file("txt"), p.dump());
      writeFile(sink.file("bin"), std::string(1000, static_cast<char>(p.value("n", 0))));
    };
    return g;
  }
};

Recipe recipeFor(int n) {
  Recipe r;
  r.generator = "counting";
  r.generator_version = 3;
  r.params = {{"n", n}};
  return r;
}

TEST(Store, MissThenHit) {
  test::TempDir dir;
  AssetStore store(dir.path());
  CountingGenerator counting;
  Generator g = counting.generator();
  EXPECT_FALSE(store.lookup(recipeFor(1), {"txt", "bin"}));
  StoreEntry baked = fetchAsset(store, g, recipeFor(1), {}, false);
  EXPECT_FALSE(baked.cached);
  EXPECT_EQ(counting.runs, 1);
  ASSERT_EQ(baked.files.size(), 2u);
  EXPECT_EQ(baked.files[0].path, dir / "counting" / (recipeFor(1).key() + ".txt"));
  EXPECT_EQ(baked.files[1].path, dir / "counting" / (recipeFor(1).key() + ".bin"));
  EXPECT_EQ(baked.files[1].bytes, 1000u);
  EXPECT_EQ(baked.files[1].hash, hashFile(baked.files[1].path).hex());

  StoreEntry hit = fetchAsset(store, g, recipeFor(1), {}, false);
  EXPECT_TRUE(hit.cached);
  EXPECT_EQ(counting.runs, 1);
  EXPECT_EQ(hit.files[1].hash, baked.files[1].hash);
  EXPECT_EQ(hit.baked_at, baked.baked_at);

  fetchAsset(store, g, recipeFor(2), {}, false);  // another recipe is another asset
  EXPECT_EQ(counting.runs, 2);
}

TEST(Store, ManifestRecordsRecipeKeyVersionHashAndTime) {
  test::TempDir dir;
  AssetStore store(dir.path());
  CountingGenerator counting;
  StoreEntry e = fetchAsset(store, counting.generator(), recipeFor(5), {}, false);
  nlohmann::json m = nlohmann::json::parse(readFile(store.manifestPath(recipeFor(5))));
  EXPECT_EQ(m["key"], e.key);
  EXPECT_EQ(m["recipe"], recipeFor(5).toJson());
  EXPECT_TRUE(m.contains("dusk_version"));
  EXPECT_THAT(m["baked_at"].get<std::string>(), ::testing::MatchesRegex("[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:]{8}Z"));
  ASSERT_EQ(m["files"].size(), 2u);
  EXPECT_EQ(m["files"][0]["path"], e.key + ".txt");
  EXPECT_EQ(m["files"][0]["xxh3_128"], hashFile(e.files[0].path).hex());
  EXPECT_EQ(m["files"][1]["bytes"], 1000);
}

// Damages the cached asset with `damage`, then checks that fetch rebakes with a warning naming the file.
template <typename Damage>
void expectRebakeAfter(Damage damage, const std::string& warning) {
  test::TempDir dir;
  AssetStore store(dir.path());
  CountingGenerator counting;
  Generator g = counting.generator();
  StoreEntry first = fetchAsset(store, g, recipeFor(7), {}, false);
  fs::path damaged = damage(store, first);
  test::CapturedLog log;
  StoreEntry again = fetchAsset(store, g, recipeFor(7), {}, false);
  EXPECT_FALSE(again.cached);
  EXPECT_EQ(counting.runs, 2);
  EXPECT_THAT(log.text(), HasSubstr(warning));
  EXPECT_THAT(log.text(), HasSubstr(damaged.string()));
  EXPECT_EQ(hashFile(again.files[1].path).hex(), first.files[1].hash);  // restored, same bytes
  test::CapturedLog quiet;
  EXPECT_TRUE(fetchAsset(store, g, recipeFor(7), {}, false).cached);
  EXPECT_EQ(quiet.text(), "");
}

TEST(Store, TruncatedFileIsRebaked) {
  expectRebakeAfter(
      [](const AssetStore&, const StoreEntry& e) {
        fs::resize_file(e.files[1].path, 10);
        return e.files[1].path;
      },
      "does not match its recorded content hash");
}

TEST(Store, EditedFileOfTheSameSizeIsRebaked) {
  expectRebakeAfter(
      [](const AssetStore&, const StoreEntry& e) {
        std::fstream f(e.files[1].path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(500);
        f.put('!');
        return e.files[1].path;
      },
      "does not match its recorded content hash");
}

TEST(Store, MissingFileIsRebaked) {
  expectRebakeAfter(
      [](const AssetStore&, const StoreEntry& e) {
        fs::remove(e.files[0].path);
        return e.files[0].path;
      },
      "is missing");
}

TEST(Store, CorruptManifestIsRebaked) {
  expectRebakeAfter(
      [](const AssetStore& store, const StoreEntry&) {
        std::ofstream(store.manifestPath(recipeFor(7)), std::ios::trunc) << "{\"key\": ";
        return store.manifestPath(recipeFor(7));
      },
      "corrupt");
}

// Edited but well-formed manifests: the file list must be the generator's (it once crashed with
// vector::_M_range_check on "files": [], and a removed entry was a hit).
void expectRebakeAfterManifestEdit(const std::function<void(nlohmann::json&)>& edit) {
  expectRebakeAfter(
      [&](const AssetStore& store, const StoreEntry&) {
        const fs::path path = store.manifestPath(recipeFor(7));
        nlohmann::json m = nlohmann::json::parse(readFile(path));
        edit(m);
        writeFile(path, m.dump(2));
        return path;
      },
      "where the generator writes [txt, bin]");
}

TEST(Store, ManifestWithNoFilesIsRebaked) {
  expectRebakeAfterManifestEdit([](nlohmann::json& m) { m["files"] = nlohmann::json::array(); });
}

TEST(Store, ManifestMissingAFileIsRebaked) {
  expectRebakeAfterManifestEdit([](nlohmann::json& m) { m["files"].erase(1); });
}

TEST(Store, ManifestWithFilesReorderedIsRebaked) {
  expectRebakeAfterManifestEdit([](nlohmann::json& m) { std::swap(m["files"][0], m["files"][1]); });
}

TEST(Store, ForceRebakesAValidAsset) {
  test::TempDir dir;
  AssetStore store(dir.path());
  CountingGenerator counting;
  Generator g = counting.generator();
  StoreEntry first = fetchAsset(store, g, recipeFor(3), {}, false);
  StoreEntry forced = fetchAsset(store, g, recipeFor(3), {}, true);
  EXPECT_FALSE(forced.cached);
  EXPECT_EQ(counting.runs, 2);
  EXPECT_EQ(forced.files[1].hash, first.files[1].hash);
}

TEST(Store, FailedGeneratorLeavesNothing) {
  test::TempDir dir;
  AssetStore store(dir.path());
  Generator g;
  g.name = "counting";
  g.version = 3;
  g.outputs = [](const Params&) { return std::vector<std::string>{"txt", "bin"}; };
  g.generate = [](const Params&, const GenerateContext&, ArtifactSink& sink) {
    writeFile(sink.file("txt"), "partial");
    throw std::runtime_error("out of noise");
  };
  try {
    fetchAsset(store, g, recipeFor(1), {}, false);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kRuntime);
    EXPECT_THAT(e.what(), HasSubstr("generator counting failed: out of noise"));
  }
  for (const auto& f : fs::recursive_directory_iterator(dir.path())) {
    std::string name = f.path().filename().string();
    EXPECT_TRUE(f.is_directory() || name.find(".lock") != std::string::npos) << "left behind: " << name;
  }
  // A generator that skips a declared output is a failure too.
  g.generate = [](const Params&, const GenerateContext&, ArtifactSink& sink) { writeFile(sink.file("txt"), "x"); };
  EXPECT_THROW(fetchAsset(store, g, recipeFor(1), {}, false), Error);
  EXPECT_FALSE(store.lookup(recipeFor(1), {"txt", "bin"}));
}

TEST(Store, IcosphereEndToEndIsDeterministic) {
  test::TempDir a;
  test::TempDir b;
  BakeScene scene = readBakeScene(defaultScene(), {"render"});
  const AssetRequest& req = scene.assets[0];
  StoreEntry ea = fetchAsset(AssetStore(a.path()), *req.generator, req.recipe, {}, false);
  GenerateContext many;
  many.jobs = 8;
  StoreEntry eb = fetchAsset(AssetStore(b.path()), *req.generator, req.recipe, many, false);
  ASSERT_EQ(ea.files.size(), 2u);
  for (size_t i = 0; i < ea.files.size(); ++i) {
    EXPECT_EQ(ea.files[i].hash, eb.files[i].hash);
    EXPECT_EQ(ea.files[i].path.filename(), eb.files[i].path.filename());
  }
}

TEST(Store, DefaultCacheDirFollowsTheEnvironment) {
  const char* saved_dusk = std::getenv("DUSK_CACHE");
  const char* saved_xdg = std::getenv("XDG_CACHE_HOME");
  std::string dusk_value = saved_dusk ? saved_dusk : "";
  std::string xdg_value = saved_xdg ? saved_xdg : "";
  ::setenv("DUSK_CACHE", "/tmp/a", 1);
  ::setenv("XDG_CACHE_HOME", "/tmp/x", 1);
  EXPECT_EQ(defaultCacheDir(), fs::path("/tmp/a"));
  ::unsetenv("DUSK_CACHE");
  EXPECT_EQ(defaultCacheDir(), fs::path("/tmp/x/dusk"));
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(defaultCacheDir(), fs::path(std::getenv("HOME")) / ".cache" / "dusk");
  if (saved_dusk) ::setenv("DUSK_CACHE", dusk_value.c_str(), 1);
  if (saved_xdg) ::setenv("XDG_CACHE_HOME", xdg_value.c_str(), 1);
}

}  // namespace
}  // namespace dusk::store
