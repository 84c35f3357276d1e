#include "dusk/frames.h"

#include <fmt/format.h>

#include <algorithm>
#include <regex>

#include "dusk/error.h"

namespace dusk {

std::string FramePattern::name(long frame) const { return fmt::format("{}{:0{}d}{}", prefix, frame, width, suffix); }

std::optional<FramePattern> parseFramePattern(const std::string& s) {
  static const std::regex kHashes("(#+)");
  static const std::regex kPrintf("%(0?)([0-9]{0,2})d");  // a width of at most 99
  std::smatch m;
  if (std::regex_search(s, m, kHashes)) return FramePattern{m.prefix().str(), m.suffix().str(), static_cast<int>(m[1].length())};
  if (std::regex_search(s, m, kPrintf)) return FramePattern{m.prefix().str(), m.suffix().str(), m[2].length() ? std::stoi(m[2].str()) : 0};
  return std::nullopt;
}

std::vector<long> parseFrameRange(const std::string& text, const std::string& option, long last_frame) {
  static const std::regex kRange("([0-9]{1,9})(?:-([0-9]{1,9})(?:x([0-9]{1,9}))?)?");
  std::smatch m;
  if (!std::regex_match(text, m, kRange)) throw usageError(fmt::format("{} {}: expected A-B, A-BxS or N, e.g. 1-48 or 1-48x2", option, text));
  const long first = std::stol(m[1].str()), last = m[2].matched ? std::stol(m[2].str()) : first;
  const long step = m[3].matched ? std::stol(m[3].str()) : 1;
  if (last < first) throw usageError(fmt::format("{} {}: the range is empty ({} > {})", option, text, first, last));
  if (step < 1) throw usageError(fmt::format("{} {}: the step must be at least 1", option, text));
  last_frame = std::min(last_frame, kMaxFrames - 1);
  if (last > last_frame) throw usageError(fmt::format("{} {}: the sequence has frames 0-{}", option, text, last_frame));
  std::vector<long> frames;
  for (long f = first; f <= last; f += step) frames.push_back(f);
  return frames;
}

}  // namespace dusk
