// ꟻLIP: the perceptual difference evaluator of Andersson et al., "FLIP: A Difference Evaluator for
// Alternating Images" (HPG 2020), and its HDR extension, Andersson et al., "Visualizing Errors in
// Rendered High Dynamic Range Images" (Eurographics 2021). Implemented here from the papers.
//
// LDR-ꟻLIP takes two linear-RGB images in [0, 1] (sRGB-encoded files are decoded first) viewed at
// `ppd` pixels per degree (default 67.02: a 0.7 m wide 3840-pixel display seen from 0.7 m):
//  - colour pipeline: linear RGB -> YCxCz, each channel filtered with the contrast sensitivity
//    function's spatial kernels (sums of Gaussians), back to linear RGB clamped to [0, 1], CIELAB
//    with the Hunt adjustment (a, b scaled by 0.01 L), HyAB distance, raised to qc = 0.7 and
//    remapped to [0, 1] against the green-blue distance with pc = 0.4, pt = 0.95;
//  - feature pipeline: edges (first Gaussian derivative) and points (second derivative), σ = 0.5 ·
//    0.082° · ppd, on the normalized luminance; ΔEf = (max(|Δedges|, |Δpoints|) / √2)^qf, qf = 0.5;
//  - per pixel: ꟻLIP = ΔEc^(1 - ΔEf).
// Kernels are applied as separable passes; pixels beyond the border repeat the edge pixel.
// HDR-ꟻLIP tone-maps both images (ACES by default, Hable, Reinhard) at exposures from
// log2(x85 / Ymax) to log2(x85 / Ymedian) of the reference (the upper median), x85 being the input the tone mapper
// maps to 0.85, max(2, ceil(range)) exposures evenly spaced, and keeps each pixel's largest LDR-ꟻLIP.
#pragma once

#include <string>
#include <vector>

#include "dusk/image.h"

namespace dusk::diff {

struct FlipOptions {
  double ppd = 67.0206;             // pixels per degree of visual angle
  std::string tonemapper = "aces";  // HDR only: aces, hable, reinhard
  int jobs = 1;                     // threads; never changes the result
};

struct FlipResult {
  bool hdr = false;
  int width = 0;
  int height = 0;
  std::vector<float> map;  // per-pixel ꟻLIP in [0, 1], row-major
  double mean = 0;
  double median = 0;
  double max = 0;
  double start_exposure = 0;  // HDR only
  double stop_exposure = 0;
  int exposures = 0;
};

// Linear RGB pixels, 3 floats per pixel. LDR values are clamped to [0, 1].
FlipResult flipLdr(const std::vector<float>& reference, const std::vector<float>& test, int width, int height,
                   const FlipOptions& options = {});
FlipResult flipHdr(const std::vector<float>& reference, const std::vector<float>& test, int width, int height,
                   const FlipOptions& options = {});

// The R, G, B channels of an image as linear RGB (decoding sRGB when `srgb_encoded`).
std::vector<float> linearRgb(const Image& image, bool srgb_encoded);

// The ꟻLIP map through the magma color map, as an sRGB-encoded RGB image (for PNG output).
Image flipColorMap(const FlipResult& flip);

}  // namespace dusk::diff
