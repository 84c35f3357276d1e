// dusk bake [SCENE.yaml] [--force] [--only NAME[,NAME]] [--export DIR]
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>

#include "commands.h"
#include "dusk/bake/scheduler.h"
#include "dusk/progress.h"

namespace dusk::cli {

namespace fs = std::filesystem;
using bake::AssetRequest;
using store::StoreEntry;

void addBakeCommand(CLI::App& app, BakeOptions& options) {
  CLI::App* cmd = app.add_subcommand("bake", "bake every asset a scene needs into the cache (default scene: the built-in configs/island.yaml)");
  cmd->add_option("scene", options.scene, "scene file (YAML)");
  cmd->add_flag("--force", options.force, "rebake even when the cache holds a valid copy");
  cmd->add_option("--only", options.only, "bake only these assets (comma-separated names)")->delimiter(',');
  cmd->add_option("--export", options.export_dir, "also copy the baked assets to DIR under readable names, with an index.json");
}

namespace {

std::string displayPath(const store::StoreEntry& e) {
  if (e.files.size() == 1) return e.files[0].path.string();
  std::vector<std::string> exts;
  for (const auto& f : e.files) exts.push_back(f.extension);
  return fmt::format("{}/{}.{{{}}}", e.files[0].path.parent_path().string(), e.key, fmt::join(exts, ","));
}

void printTable(const std::vector<const AssetRequest*>& assets, const std::vector<store::StoreEntry>& entries) {
  std::vector<std::array<std::string, 7>> rows;
  rows.push_back({"asset", "generator", "key", "status", "time", "size", "path"});
  for (size_t i = 0; i < assets.size(); ++i) {
    const store::StoreEntry& e = entries[i];
    rows.push_back({assets[i]->name, e.recipe.generator, e.key.substr(0, store::kShortKeyLength),
                    e.cached ? "cached" : "baked", formatSeconds(e.bake_seconds), formatBytes(e.totalBytes()),
                    displayPath(e)});
  }
  std::array<size_t, 7> width{};
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const auto& r : rows) {
    std::string line;
    for (size_t c = 0; c < r.size(); ++c) {
      bool right = c == 4 || c == 5;
      if (c + 1 == r.size()) line += r[c];
      else line += right ? fmt::format("{:>{}}  ", r[c], width[c]) : fmt::format("{:<{}}  ", r[c], width[c]);
    }
    std::fputs((line + "\n").c_str(), stdout);
  }
}

}  // namespace

int runBake(const GlobalOptions& global, const BakeOptions& options) {
  auto start = std::chrono::steady_clock::now();
  ConfigDocument doc = options.scene ? loadConfigFile(*options.scene) : bake::defaultScene();
  bake::BakeScene scene = readScene(doc);
  const std::vector<size_t> order = bake::bakeOrder(scene, options.only);
  std::vector<const AssetRequest*> assets;
  for (size_t i : order) assets.push_back(&scene.assets[i]);

  store::AssetStore store(global.cache ? *global.cache : store::defaultCacheDir());
  int jobs = global.effectiveJobs();
  std::vector<store::StoreEntry> entries;
  {
    Progress progress(progressModeFor(global.progress, global.quiet, ::isatty(STDERR_FILENO) == 1), assets.size());
    entries = bake::bakeAll(store, scene, order, options.force, jobs, progress);
  }
  nlohmann::json index;
  if (options.export_dir) index = bake::exportAssets(*options.export_dir, scene.name, assets, entries);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (global.json) {
    nlohmann::json out = {{"scene", scene.name}, {"cache", store.root().string()}, {"seconds", seconds}, {"assets", nlohmann::json::array()}};
    for (size_t i = 0; i < assets.size(); ++i) {
      const store::StoreEntry& e = entries[i];
      nlohmann::json files = nlohmann::json::array();
      for (const auto& f : e.files) files.push_back({{"path", f.path.string()}, {"bytes", f.bytes}, {"xxh3_128", f.hash}});
      out["assets"].push_back({{"asset", assets[i]->name},
                               {"generator", e.recipe.generator},
                               {"key", e.key},
                               {"status", e.cached ? "cached" : "baked"},
                               {"seconds", e.bake_seconds},
                               {"bytes", e.totalBytes()},
                               {"files", files}});
    }
    if (options.export_dir) out["export"] = {{"dir", options.export_dir->string()}, {"index", index}};
    std::fputs((out.dump(2) + "\n").c_str(), stdout);
  } else if (!global.quiet) {
    printTable(assets, entries);
    size_t baked = std::count_if(entries.begin(), entries.end(), [](const store::StoreEntry& e) { return !e.cached; });
    std::fputs(fmt::format("{} assets ({} baked, {} cached) in {}{}\n", entries.size(), baked, entries.size() - baked,
                           formatSeconds(seconds),
                           options.export_dir ? fmt::format("; exported to {}", options.export_dir->string()) : "")
                   .c_str(),
               stdout);
  }
  return 0;
}

}  // namespace dusk::cli
