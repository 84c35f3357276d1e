// Fuzz target: a glTF binary (.glb) through dusk info's reader (the JSON chunk, the accessors,
// Draco-compressed primitives).
#include "dusk/io/gltf.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return dusk::fuzz::expectErrorsOnly([&] { dusk::io::inspectGlb(dusk::fuzz::bytes(data, size), "fuzz.glb"); });
}
