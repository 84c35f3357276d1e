// Frame numbers in file names and frame ranges on the command line.
//
// A pattern holds one run of N '#' (N-digit zero-padded frame) or a printf-style %d / %0Nd (N < 100), e.g.
// "renders/island.####.exr" or "renders/island.%04d.exr". A range is "A-B" or "A-B xS" written
// "A-BxS" (every S-th frame from A to B inclusive) or a single frame "N".
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dusk {

struct FramePattern {
  std::string prefix, suffix;
  int width = 0;  // zero padding; 0: none
  std::string name(long frame) const;
};

// The pattern in `text`, or nullopt when it has no '#' run and no %d.
std::optional<FramePattern> parseFramePattern(const std::string& text);

// At most this many frames in a range (the longest sequence a scene may have).
inline constexpr long kMaxFrames = 100000;

// The frames of "A-B[xS]" or "N", none above `last_frame` (a sequence's frames are
// 0..last_frame; never more than kMaxFrames); a usage Error naming `option` and what is allowed otherwise. The range is checked
// before any frame is listed.
std::vector<long> parseFrameRange(const std::string& text, const std::string& option, long last_frame = kMaxFrames - 1);

}  // namespace dusk
