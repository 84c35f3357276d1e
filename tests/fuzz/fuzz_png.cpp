// Fuzz target: a PNG file through OpenImageIO as dusk info, dusk diff and heightmap_file read it
// (the header, then the pixels, with dusk's size limits).
#include "dusk/io/image_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = dusk::fuzz::scratchFile(dusk::fuzz::bytes(data, size), "in.png");
  dusk::fuzz::expectErrorsOnly([&] { dusk::io::inspectImage(path); });
  return dusk::fuzz::expectErrorsOnly([&] { dusk::io::readImage(path); });
}
