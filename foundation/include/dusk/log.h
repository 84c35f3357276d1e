// Logging to stderr through spdlog, as "dusk: warning: ...". -q shows errors only, -v adds debug.
#pragma once

#include <spdlog/spdlog.h>

#include <string>
#include <string_view>

namespace dusk {

enum class Verbosity { kQuiet, kNormal, kVerbose };

// Configures the default spdlog logger (stderr, "dusk: <level>: <message>", each line through
// printableText). Call once at start-up.
void setupLogging(Verbosity verbosity);

// text with every byte that is not valid UTF-8, and every control character but newline and tab,
// written as \xHH: a file name or a corrupt file's bytes quoted in a message cannot garble the
// terminal or a UTF-8 log.
std::string printableText(std::string_view text);

}  // namespace dusk
