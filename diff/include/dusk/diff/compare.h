// Image comparison with OpenImageIO testsuite (idiff) semantics, for `dusk diff` and the golden
// tests.
//
// For every pixel and every compared channel the error is |a - b| (after --scale). A pixel "fails"
// when any channel's error exceeds `fail`, and "warns" when any exceeds `warn` (both counted
// independently). The verdict:
//   FAIL  when more than `failpercent` percent of the pixels fail, or any error exceeds `hardfail`,
//         or the images differ in size or channels, or either has NaN/Inf where the other differs;
//   WARN  otherwise, when more than `warnpercent` percent of the pixels warn, or any error exceeds
//         `hardwarn` (this holds also when no pixel fails, unlike OIIO 2.4's idiff);
//   PASS  otherwise.
// Mean and RMS error are over all compared values; PSNR = 20·log10(peak / RMS), peak being the
// largest value of either image but at least 1, as idiff computes it (infinite when equal).
// A pixel where either image has a NaN or an infinity is not averaged: it is counted (per image
// and per channel), reported, and is a failing pixel unless both hold the very same non-finite
// value (NaN vs NaN, +Inf vs +Inf), which is reported but not a difference.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dusk/image.h"

namespace dusk::diff {

struct CompareThresholds {
  double fail = 0.004;
  double failpercent = 0.02;  // percent of pixels
  double hardfail = 0.012;
  double warn = 0.004;
  double warnpercent = 0.0;  // percent of pixels
  double hardwarn = std::numeric_limits<double>::infinity();
};

enum class AlphaMode {
  kCompare,      // alpha is compared like any other channel
  kIgnore,       // alpha is not compared
  kPremultiply,  // color channels are multiplied by their own alpha before comparing; alpha compared too
};

struct CompareOptions {
  CompareThresholds thresholds;
  std::vector<std::string> channels;  // empty: every channel (both images must have the same set)
  AlphaMode alpha = AlphaMode::kCompare;
  double scale = 1.0;  // both images are multiplied by this before comparing (float images with large values)
  int jobs = 1;        // threads; never changes the result
};

enum class Verdict { kPass, kWarn, kFail };
const char* verdictName(Verdict v);  // "PASS", "WARN", "FAIL"

struct ChannelResult {
  std::string name;
  double mean = 0;
  double rms = 0;
  double max = 0;
  int max_x = 0;
  int max_y = 0;
  size_t nonfinite = 0;  // values where a or b is NaN/Inf
};

struct CompareResult {
  Verdict verdict = Verdict::kPass;
  std::vector<std::string> problems;  // why it failed or warned, in words; size/channel mismatch
  bool comparable = true;             // false: size or channel mismatch, nothing compared
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;  // compared channels, in A's order
  double mean = 0;
  double rms = 0;
  double psnr = std::numeric_limits<double>::infinity();
  double max = 0;
  int max_x = 0;
  int max_y = 0;
  std::string max_channel;
  std::vector<float> max_a;  // the compared channels of both images at the max-error pixel
  std::vector<float> max_b;
  std::string max_part;  // multi-part files: the part holding the max error
  double peak = 0;       // the largest value of either image (for PSNR)
  size_t pixels = 0;
  size_t nwarn = 0;
  size_t nfail = 0;
  size_t nonfinite_a = 0;  // pixels with a NaN or Inf in a compared channel
  size_t nonfinite_b = 0;
  size_t nonfinite_pixels = 0;  // pixels where the non-finite values differ (these fail)
  std::vector<ChannelResult> per_channel;
  double warnPercent() const { return pixels ? 100.0 * static_cast<double>(nwarn) / static_cast<double>(pixels) : 0; }
  double failPercent() const { return pixels ? 100.0 * static_cast<double>(nfail) / static_cast<double>(pixels) : 0; }
};

CompareResult compareImages(const Image& a, const Image& b, const CompareOptions& options = {});
// Sets verdict and problems from the counts and the max error (the rules above).
void judge(CompareResult& r, const CompareThresholds& thresholds);
// The result of a multi-part file (volume slices, mip levels, material layers) as one image of
// all its parts: counts and percentages over every part's pixels, means and RMS over every value,
// the largest error and the part it is in. Per-channel figures are not combined.
CompareResult combineParts(const std::vector<CompareResult>& parts, const std::vector<std::string>& names,
                           const CompareThresholds& thresholds);

// The absolute difference of the compared channels, times `scale` (scale <= 0: 1 / max error, so
// the largest difference is 1). NaN/Inf differences are written as 1 (times scale when positive).
Image differenceImage(const Image& a, const Image& b, const CompareOptions& options, double scale);

}  // namespace dusk::diff
