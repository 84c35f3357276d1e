#include "dusk/error.h"

#include <string_view>

#include "dusk/check.h"

#include <fmt/format.h>

namespace dusk {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  if (column <= 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, column);
}

Error runtimeError(const std::string& message) { return Error(ExitCode::kRuntime, message); }

Error usageError(const std::string& message) { return Error(ExitCode::kUsage, message); }

Error configError(const SourceLocation& where, const std::string& key_path, const std::string& message) {
  std::string text = where.str();
  if (!key_path.empty()) text += ": " + key_path;
  return Error(ExitCode::kUsage, fmt::format("{}: {}", text, message));
}

void checkFailed(std::string_view file, int line, std::string_view condition, const std::string& message) {
  // The path from the repository root, as the sources name their includes.
  for (std::string_view root : {"/foundation/", "/bake/", "/render/", "/astro/", "/diff/", "/cli/", "/tests/"}) {
    if (const size_t at = file.rfind(root); at != std::string_view::npos) {
      file.remove_prefix(at + 1);
      break;
    }
  }
  throw Error(ExitCode::kInternal, fmt::format("internal error at {}:{}: {} failed{}{} (a bug in dusk: please report it)", file, line,
                                               condition, message.empty() ? "" : ": ", message));
}

}  // namespace dusk
