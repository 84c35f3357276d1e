// DUSK_CHECK: invariants of dusk's own code. A failed check is a bug in dusk, never a user's
// mistake (those are dusk::Error with a message the user can act on, see error.h): it throws an
// Error with ExitCode::kInternal (exit 4) naming the source file, line and condition, so that the
// CLI reports "dusk: error: internal error at render/renderer.cpp:120: ..." and RAII still removes
// temp files. Checks are always on: keep them to cheap conditions.
//
//   DUSK_CHECK(count < max, "more than {} passes", max);
//   DUSK_CHECK(texture != 0);
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

#include "dusk/error.h"

namespace dusk {

// The Error a failed check throws (see DUSK_CHECK).
[[noreturn]] void checkFailed(std::string_view file, int line, std::string_view condition, const std::string& message);

}  // namespace dusk

#define DUSK_CHECK(condition, ...)                                                                         \
  do {                                                                                                     \
    if (!(condition)) ::dusk::checkFailed(__FILE__, __LINE__, #condition, ::dusk::detail::checkMessage(__VA_ARGS__)); \
  } while (false)

namespace dusk::detail {
inline std::string checkMessage() { return {}; }
template <typename... Args>
std::string checkMessage(fmt::format_string<Args...> format, Args&&... args) {
  return fmt::format(format, std::forward<Args>(args)...);
}
}  // namespace dusk::detail
