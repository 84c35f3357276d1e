// What the fuzz targets share: the libFuzzer entry point, the rule for what counts as a finding,
// and a scratch file for readers that take a path.
//
// A target feeds its input to one of dusk's readers. A dusk::Error (a clear message and an exit
// code) is the expected outcome for bad input; anything else escaping (another exception, a
// crash, a sanitizer report, a hang, or memory beyond libFuzzer's -rss_limit_mb) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "dusk/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace dusk::fuzz {

inline std::string_view bytes(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// Writes the input to this process's scratch file NAME (its extension picks the reader) and returns its path.
inline std::filesystem::path scratchFile(std::string_view input, const std::string& name) {
  struct Scratch {  // removed when the process exits
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dusk-fuzz-" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  std::filesystem::path path = scratch.dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(input.data(), static_cast<std::streamsize>(input.size()));
  return path;
}

// Runs f; a dusk::Error is the expected answer to bad input.
template <typename F>
int expectErrorsOnly(F&& f) {
  try {
    f();
  } catch (const dusk::Error&) {
  }
  return 0;
}

}  // namespace dusk::fuzz
