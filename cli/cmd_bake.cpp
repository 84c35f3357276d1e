// dusk bake [SCENE.yaml] [--force] [--only NAME[,NAME]] [--export DIR]
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <map>
#include <thread>

#include "bake/core/atomic_file.h"
#include "bake/core/error.h"
#include "bake/core/progress.h"
#include "bake/core/version.h"
#include "bake/store/scene.h"
#include "bake/store/store.h"
#include "cli/commands.h"

namespace dusk::cli {

namespace fs = std::filesystem;
using bake::AssetRequest;
using bake::StoreEntry;

void addBakeCommand(CLI::App& app, BakeOptions& options) {
  CLI::App* cmd = app.add_subcommand("bake", "bake every asset a scene needs into the cache (default scene: the built-in configs/island.yaml)");
  cmd->add_option("scene", options.scene, "scene file (YAML)");
  cmd->add_flag("--force", options.force, "rebake even when the cache holds a valid copy");
  cmd->add_option("--only", options.only, "bake only these assets (comma-separated names)")->delimiter(',');
  cmd->add_option("--export", options.export_dir, "also copy the baked assets to DIR under readable names, with an index.json");
}

namespace {

}  // namespace

// Bakes the assets (in bake order: inputs first) on up to `jobs` threads, a level of the
// dependency graph at a time; the first error (in that order) is rethrown once all workers are
// done, so no file is left half-written and nothing is baked from a failed input.
std::vector<StoreEntry> bakeAll(const bake::AssetStore& store, const bake::BakeScene& scene, const std::vector<size_t>& order,
                                bool force, int jobs, Progress& progress) {
  std::map<size_t, size_t> position;  // scene index -> index in order
  for (size_t k = 0; k < order.size(); ++k) position[order[k]] = k;
  std::vector<int> level(order.size(), 0);
  int levels = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    for (const auto& [param, j] : scene.assets[order[k]].inputs) level[k] = std::max(level[k], level[position.at(j)] + 1);
    levels = std::max(levels, level[k] + 1);
  }
  std::vector<StoreEntry> entries(order.size());
  std::vector<std::exception_ptr> errors(order.size());
  for (int l = 0; l < levels; ++l) {
    std::vector<size_t> batch;
    for (size_t k = 0; k < order.size(); ++k) {
      if (level[k] == l) batch.push_back(k);
    }
    std::atomic<size_t> next{0};
    auto worker = [&]() {
      for (size_t b = next++; b < batch.size(); b = next++) {
        const size_t k = batch[b];
        const AssetRequest& a = scene.assets[order[k]];
        progress.started(a.name);
        try {
          bake::GenerateContext ctx;
          ctx.jobs = jobs;
          ctx.locals = a.locals;
          for (const auto& [param, j] : a.inputs) {
            const size_t input = position.at(j);
            if (errors[input]) throw runtimeError(fmt::format("input {} of {} failed", scene.assets[j].name, a.name));
            ctx.inputs[param] = entries[input].files.at(0).path;
          }
          entries[k] = store.fetch(*a.generator, a.recipe, ctx, force);
          progress.finished(a.name, fmt::format("{} ({})", entries[k].cached ? "cached" : "baked", formatSeconds(entries[k].bake_seconds)));
        } catch (...) {
          errors[k] = std::current_exception();
          progress.finished(a.name, "failed");
        }
      }
    };
    size_t threads = std::min<size_t>(static_cast<size_t>(jobs), batch.size());
    if (threads <= 1) {
      worker();
    } else {
      std::vector<std::jthread> pool;
      for (size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    }
  }
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return entries;
}

namespace {

std::string displayPath(const StoreEntry& e) {
  if (e.files.size() == 1) return e.files[0].path.string();
  std::vector<std::string> exts;
  for (const auto& f : e.files) exts.push_back(f.extension);
  return fmt::format("{}/{}.{{{}}}", e.files[0].path.parent_path().string(), e.key, fmt::join(exts, ","));
}

void printTable(const std::vector<const AssetRequest*>& assets, const std::vector<StoreEntry>& entries) {
  std::vector<std::array<std::string, 7>> rows;
  rows.push_back({"asset", "generator", "key", "status", "time", "size", "path"});
  for (size_t i = 0; i < assets.size(); ++i) {
    const StoreEntry& e = entries[i];
    rows.push_back({assets[i]->name, e.recipe.generator, e.key.substr(0, bake::kShortKeyLength),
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

nlohmann::json exportAssets(const fs::path& dir, const std::string& scene_name,
                            const std::vector<const AssetRequest*>& assets, const std::vector<StoreEntry>& entries) {
  std::map<std::string, int> uses;
  std::vector<std::string> bases;
  for (size_t i = 0; i < assets.size(); ++i) {
    bases.push_back(assets[i]->generator->exportName(entries[i].recipe.params));
    ++uses[bases.back()];
  }
  nlohmann::json index = {{"dusk_version", kVersion}, {"scene", scene_name}, {"assets", nlohmann::json::array()}};
  for (size_t i = 0; i < assets.size(); ++i) {
    // Two assets with the same readable name (same generator and size, other parameters) keep
    // their asset name as a suffix.
    std::string base = uses[bases[i]] > 1 ? fmt::format("{}_{}", bases[i], assets[i]->name) : bases[i];
    nlohmann::json files = nlohmann::json::array();
    for (const bake::StoredFile& f : entries[i].files) {
      std::string name = fmt::format("{}.{}", base, f.extension);
      AtomicFile out(dir / name);
      std::error_code ec;
      fs::copy_file(f.path, out.tempPath(), fs::copy_options::overwrite_existing, ec);
      if (ec) throw runtimeError(fmt::format("cannot export {} to {}: {}", f.path.string(), (dir / name).string(), ec.message()));
      out.commit();
      files.push_back({{"path", name}, {"bytes", f.bytes}, {"xxh3_128", f.hash}});
    }
    index["assets"].push_back({{"asset", assets[i]->name},
                               {"generator", entries[i].recipe.generator},
                               {"key", entries[i].key},
                               {"recipe", entries[i].recipe.toJson()},
                               {"files", files}});
  }
  writeFileAtomic(dir / "index.json", index.dump(2) + "\n");
  return index;
}

}  // namespace

int runBake(const GlobalOptions& global, const BakeOptions& options) {
  auto start = std::chrono::steady_clock::now();
  ConfigDocument doc = options.scene ? loadConfigFile(*options.scene) : bake::defaultScene();
  bake::BakeScene scene = bake::readBakeScene(doc);
  const std::vector<size_t> order = bake::bakeOrder(scene, options.only);
  std::vector<const AssetRequest*> assets;
  for (size_t i : order) assets.push_back(&scene.assets[i]);

  bake::AssetStore store(global.cache ? *global.cache : bake::defaultCacheDir());
  int jobs = global.effectiveJobs();
  std::vector<StoreEntry> entries;
  {
    Progress progress(progressModeFor(global.progress, global.quiet, ::isatty(STDERR_FILENO) == 1), assets.size());
    entries = bakeAll(store, scene, order, options.force, jobs, progress);
  }
  nlohmann::json index;
  if (options.export_dir) index = exportAssets(*options.export_dir, scene.name, assets, entries);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (global.json) {
    nlohmann::json out = {{"scene", scene.name}, {"cache", store.root().string()}, {"seconds", seconds}, {"assets", nlohmann::json::array()}};
    for (size_t i = 0; i < assets.size(); ++i) {
      const StoreEntry& e = entries[i];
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
    size_t baked = std::count_if(entries.begin(), entries.end(), [](const StoreEntry& e) { return !e.cached; });
    std::fputs(fmt::format("{} assets ({} baked, {} cached) in {}{}\n", entries.size(), baked, entries.size() - baked,
                           formatSeconds(seconds),
                           options.export_dir ? fmt::format("; exported to {}", options.export_dir->string()) : "")
                   .c_str(),
               stdout);
  }
  return 0;
}

}  // namespace dusk::cli
