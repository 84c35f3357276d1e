// Fuzz target: a Draco (.drc) mesh through dusk info's reader.
#include "dusk/io/gltf.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return dusk::fuzz::expectErrorsOnly([&] { dusk::io::inspectDraco(dusk::fuzz::bytes(data, size), "fuzz.drc"); });
}
