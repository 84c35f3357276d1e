// Fuzz target: the frame-name patterns of render.output/preview and the --frames ranges. The input
// is "PATTERN\nRANGE\nLAST": a pattern to parse and name a few frames with, a range to list, and
// the sequence's last frame.
#include <charconv>

#include "dusk/frames.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view in = dusk::fuzz::bytes(data, size);
  auto line = [&in] {
    size_t end = in.find('\n');
    std::string_view l = in.substr(0, end);
    in.remove_prefix(end == std::string_view::npos ? in.size() : end + 1);
    return std::string(l);
  };
  const std::string pattern = line(), range = line(), last_text = line();
  if (auto p = dusk::parseFramePattern(pattern)) {
    for (long frame : {0L, 7L, 99999L, dusk::kMaxFrames - 1}) (void)p->name(frame);
  }
  long last = dusk::kMaxFrames - 1;
  std::from_chars(last_text.data(), last_text.data() + last_text.size(), last);
  return dusk::fuzz::expectErrorsOnly([&] {
    std::vector<long> frames = dusk::parseFrameRange(range, "--frames", last);
    if (frames.size() > static_cast<size_t>(dusk::kMaxFrames)) __builtin_trap();  // the documented bound
  });
}
