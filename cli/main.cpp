// dusk: the command line. Parses arguments (CLI11), sets up logging, runs one subcommand and maps
// every outcome onto the documented exit codes (see ExitCode in dusk/error.h).
#include <fmt/format.h>
#include <unistd.h>

#include <fmt/ranges.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

#include "commands.h"
#include "dusk/atomic_file.h"
#include "dusk/config.h"
#include "dusk/error.h"
#include "dusk/log.h"
#include "dusk/version.h"

namespace dusk::cli {

CLI::Validator number(double lo, double hi, bool allow_infinity) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return fmt::format("{} is not a number", text);
        if (std::isnan(v) || (std::isinf(v) && !(allow_infinity && v > 0))) {
          return fmt::format("{} is not allowed: expected a finite number in {}..{}{}", text, lo, hi, allow_infinity ? " (or inf)" : "");
        }
        if (std::isfinite(v) && (v < lo || v > hi)) return fmt::format("{} is not in {}..{}", text, lo, hi);
        return {};
      },
      fmt::format("NUMBER in {}..{}{}", lo, hi, allow_infinity ? " or inf" : ""));
}


int GlobalOptions::effectiveJobs() const {
  if (jobs > 0) return jobs;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {

constexpr const char* kExitCodes =
    "Exit codes:\n"
    "  0  success\n"
    "  1  runtime failure (I/O, GL, generator, unreadable input)\n"
    "  2  usage or config error (nothing is written)\n"
    "  3  a comparison found a difference (dusk diff)\n"
    "  4  internal error (a bug in dusk)\n"
    "  130, 143  interrupted by SIGINT, SIGTERM (unfinished files removed)\n";

// The first positional argument when it names no command (CLI11 would only say that a command is
// required). Values of the shared options that take one are skipped.
std::optional<std::string> unknownCommand(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") return std::nullopt;
    if (arg == "--cache" || arg == "--jobs" || arg == "-j" || arg == "--progress") {
      ++i;
      continue;
    }
    if (!arg.empty() && arg[0] == '-') continue;
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->check_name(arg)) return std::nullopt;
    }
    return arg;
  }
  return std::nullopt;
}

int run(int argc, char** argv) {
  CLI::App app{"dusk: offline asset baker and headless renderer for natural outdoor environments", "dusk"};
  app.footer(kExitCodes);
  app.set_version_flag("--version", std::string("dusk ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough();

  GlobalOptions global;
  app.add_option("--cache", global.cache, "asset cache directory (default: $DUSK_CACHE, else $XDG_CACHE_HOME/dusk, else ~/.cache/dusk)");
  app.add_option("--jobs,-j", global.jobs, "worker threads (default: number of cores)")->check(CLI::Range(1, 1024));
  app.add_option("--progress", global.progress, "progress on stderr: auto (live line on a terminal, one line per item otherwise), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  app.add_flag("--json", global.json, "print a machine-readable JSON summary on stdout (and nothing else there)");
  auto* quiet = app.add_flag("-q,--quiet", global.quiet, "errors only on stderr");
  app.add_flag("-v,--verbose", global.verbose, "debug messages on stderr")->excludes(quiet);

  BakeOptions bake;
  addBakeCommand(app, bake);
  InfoOptions info;
  addInfoCommand(app, info);
#ifdef DUSK_HAVE_RENDER
  RenderOptions render;
  addRenderCommand(app, render);
#endif
  DiffOptions diff;
  addDiffCommand(app, diff);
  SunOptions sun;
  addSunCommand(app, sun);
  SchemaOptions schema;
  addSchemaCommand(app, schema);

  if (auto unknown = unknownCommand(app, argc, argv)) {
    std::string message = fmt::format("unknown command \"{}\"", *unknown);
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (auto guess = closestMatch(*unknown, names)) message += fmt::format(" (did you mean \"{}\"?)", *guess);
    std::fprintf(stderr, "dusk: error: %s; commands: %s\nRun 'dusk --help' for usage.\n", printableText(message).c_str(),
                 fmt::format("{}", fmt::join(names, ", ")).c_str());
    return static_cast<int>(ExitCode::kUsage);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version: printed on stdout, exit 0
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "dusk: error: %s\nRun 'dusk --help' for usage.\n", printableText(e.what()).c_str());
    return static_cast<int>(ExitCode::kUsage);
  }

  setupLogging(global.quiet ? Verbosity::kQuiet : global.verbose ? Verbosity::kVerbose : Verbosity::kNormal);
  if (app.got_subcommand("bake")) return runBake(global, bake);
  if (app.got_subcommand("info")) return runInfo(global, info);
  if (app.got_subcommand("diff")) return runDiff(global, diff);
#ifdef DUSK_HAVE_RENDER
  if (app.got_subcommand("render")) return runRender(global, render);
#endif
  if (app.got_subcommand("sun")) return runSun(global, sun);
  if (app.got_subcommand("schema")) return runSchema(global, schema);
  return static_cast<int>(ExitCode::kUsage);
}

}  // namespace
}  // namespace dusk::cli

namespace {
void printError(const std::string& message) {
  std::fflush(stdout);
  std::string line = "dusk: error: " + dusk::printableText(message) + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
}
}  // namespace

int main(int argc, char** argv) {
  dusk::removeTempsOnInterrupt();  // before any thread starts
  try {
    return dusk::cli::run(argc, argv);
  } catch (const dusk::Error& e) {
    printError(e.what());
    return static_cast<int>(e.exitCode());
  } catch (const std::logic_error& e) {  // a precondition of dusk's own code (or a library's) broken: a bug
    printError(fmt::format("internal error: {} (a bug in dusk: please report it)", e.what()));
    return static_cast<int>(dusk::ExitCode::kInternal);
  } catch (const std::exception& e) {
    printError(e.what());
    return static_cast<int>(dusk::ExitCode::kRuntime);
  }
}
