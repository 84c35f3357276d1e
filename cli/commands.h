// The dusk subcommands. main.cpp parses the command line with CLI11, fills GlobalOptions and the
// command's own options, and calls run*(); every failure is a dusk::Error caught in main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include "dusk/bake/scene.h"
#include "dusk/bake/scheduler.h"
#include "dusk/diff/compare.h"
#include "dusk/progress.h"
#include "dusk/store/store.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dusk::cli {

// The top-level sections of a scene file besides `bake` (and `seed`), each read by its stage.
inline const std::vector<std::string> kOtherSections = {"render"};
// Their references (the render section when dusk is built with the renderer).
std::vector<bake::SceneSection> sceneSections();
// Reads a scene file's bake section and checks every other section (config Errors, exit 2).
bake::BakeScene readScene(const ConfigDocument& doc);

// The check of a number option: a finite number (CLI11's own range checks let NaN through) in
// lo..hi; with allow_infinity, +inf is accepted too (a threshold that is off).
CLI::Validator number(double lo, double hi, bool allow_infinity = false);

// Options shared by every subcommand (accepted before or after the subcommand name).
struct GlobalOptions {
  std::optional<std::filesystem::path> cache;  // --cache; else defaultCacheDir()
  int jobs = 0;                                // --jobs; 0: number of cores
  std::string progress = "auto";               // --progress auto|always|never
  bool json = false;                           // --json: machine-readable summary on stdout only
  bool quiet = false;                          // -q
  bool verbose = false;                        // -v
  int effectiveJobs() const;
};

struct BakeOptions {
  std::optional<std::filesystem::path> scene;  // default: the embedded configs/island.yaml
  bool force = false;
  std::vector<std::string> only;
  std::optional<std::filesystem::path> export_dir;
};
void addBakeCommand(CLI::App& app, BakeOptions& options);
int runBake(const GlobalOptions& global, const BakeOptions& options);

struct RenderOptions {
  std::optional<std::filesystem::path> scene;
  std::string frames;      // A-B[xS]: a subset of the sequence
  std::string resolution;  // WxH: overrides the scene's
  std::string gl = "osmesa";
  std::optional<std::filesystem::path> shader_dir;
  bool resume = false;
  int samples = 0;  // 0: the scene's render.samples
};
void addRenderCommand(CLI::App& app, RenderOptions& options);
int runRender(const GlobalOptions& global, const RenderOptions& options);

struct InfoOptions {
  std::filesystem::path file;
  bool verify = false;  // read every pixel (or vertex) too, not only the header
  std::vector<std::string> gl;  // --gl [osmesa|egl]: describe the OpenGL context instead of a file
  CLI::Option* gl_option = nullptr;
};
void addInfoCommand(CLI::App& app, InfoOptions& options);
int runInfo(const GlobalOptions& global, const InfoOptions& options);

struct DiffOptions {
  std::string a, b;
  diff::CompareThresholds thresholds;
  std::vector<std::string> channels;
  std::string alpha = "compare";
  double scale = 1.0;
  std::string frames;
  std::optional<std::filesystem::path> out;
  double out_scale = 0.0;  // 0: 1 / max error
  std::vector<std::string> metrics;
  bool flip = false;
  double flip_fail = 0.05;
  std::string flip_mode = "auto";
  double ppd = 67.0206;
  std::string tonemapper = "aces";
};
void addDiffCommand(CLI::App& app, DiffOptions& options);
int runDiff(const GlobalOptions& global, DiffOptions& options);

struct SunOptions {
  double latitude = 0, longitude = 0, elevation = 0;
  std::string date, time = "12:00:00", tz = "+00:00";
  double pressure = 1013.25, temperature = 12;
  std::optional<double> delta_t;
};

void addSunCommand(CLI::App& app, SunOptions& options);
int runSun(const GlobalOptions& global, const SunOptions& options);

struct SchemaOptions {
  bool markdown = false;
};
void addSchemaCommand(CLI::App& app, SchemaOptions& options);
int runSchema(const GlobalOptions& global, const SchemaOptions& options);

}  // namespace dusk::cli
