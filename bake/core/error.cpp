#include "bake/core/error.h"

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

}  // namespace dusk
