// Logging to stderr through spdlog, as "dusk: warning: ...". -q shows errors only, -v adds debug.
#pragma once

#include <spdlog/spdlog.h>

namespace dusk {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// Configures the default spdlog logger (stderr, "dusk: <level>: <message>"). Call once at start-up.
void setupLogging(Verbosity verbosity);

}  // namespace dusk
