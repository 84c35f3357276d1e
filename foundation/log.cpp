#include "dusk/log.h"

#include <spdlog/sinks/stdout_sinks.h>

namespace dusk {

void setupLogging(Verbosity verbosity) {
  auto logger = spdlog::stderr_logger_mt("dusk");
  logger->set_pattern("dusk: %l: %v");
  switch (verbosity) {
    case Verbosity::kQuiet:
      logger->set_level(spdlog::level::err);
      break;
    case Verbosity::kNormal:
      logger->set_level(spdlog::level::info);
      break;
    case Verbosity::kVerbose:
      logger->set_level(spdlog::level::debug);
      break;
  }
  spdlog::set_default_logger(logger);
}

}  // namespace dusk
