// Fuzz target: an EXR file through what dusk info, dusk diff and the asset store read (the header
// of every part, then every part's pixels).
#include "dusk/io/exr_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = dusk::fuzz::scratchFile(dusk::fuzz::bytes(data, size), "in.exr");
  dusk::fuzz::expectErrorsOnly([&] { dusk::io::inspectExr(path); });
  dusk::fuzz::expectErrorsOnly([&] { dusk::io::readExrParts(path); });
  return dusk::fuzz::expectErrorsOnly([&] { dusk::io::readExr(path); });
}
