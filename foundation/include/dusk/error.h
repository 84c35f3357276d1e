// dusk::Error — the exception type library code throws for what a user can act on.
//
// Every error carries a message a user can act on, the exit code the CLI maps it to, and, when the
// problem comes from a config file, its location (file:line:column, 1-based) and key path. A bug
// in dusk's own code is a failed DUSK_CHECK (dusk/check.h): an Error with ExitCode::kInternal.
// cli/main.cpp catches it, prints `dusk: error: <what()>` and exits with exitCode(); library code
// catches only to add context (the render settings turn the camera path's std::invalid_argument
// into a config Error at the key).
#pragma once

#include <stdexcept>
#include <string>

namespace dusk {

// The documented exit codes of the `dusk` executable.
enum class ExitCode : int {
  kSuccess = 0,     // everything worked
  kRuntime = 1,     // I/O, GL or generator failure, unreadable input
  kUsage = 2,       // bad command line or bad config
  kDifference = 3,  // a comparison found a difference (dusk diff)
  kInternal = 4,    // a bug in dusk: an internal check failed (dusk/check.h)
};

struct SourceLocation {
  std::string file;  // as the user named it
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown

  // "file:line:column", "file:line" or "file", whichever is known.
  std::string str() const;
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode exitCode() const { return code_; }

 private:
  ExitCode code_;
};

// A runtime failure (exit 1).
Error runtimeError(const std::string& message);
// A usage error on the command line (exit 2).
Error usageError(const std::string& message);
// A config error at a location and key path: "<loc>: <key_path>: <message>" (exit 2).
Error configError(const SourceLocation& where, const std::string& key_path, const std::string& message);

}  // namespace dusk
