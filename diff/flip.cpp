// ꟻLIP; see flip.h. P. Andersson et al., "FLIP: A Difference Evaluator for Alternating Images"
// (HPG 2020) and "Visualizing Errors in Rendered High Dynamic Range Images" (Eurographics 2021).
#include "dusk/diff/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "dusk/parallel.h"

namespace dusk::diff {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// Linear sRGB (D65) to CIE XYZ and back.
constexpr float kToXyz[3][3] = {{10135552.0f / 24577794.0f, 8788810.0f / 24577794.0f, 4435075.0f / 24577794.0f},
                                {2613072.0f / 12288897.0f, 8788810.0f / 12288897.0f, 887015.0f / 12288897.0f},
                                {1425312.0f / 73733382.0f, 8788810.0f / 73733382.0f, 70074185.0f / 73733382.0f}};
constexpr float kFromXyz[3][3] = {{3.241003275f, -1.537398934f, -0.498615861f},
                                  {-0.969224334f, 1.875930071f, 0.041554224f},
                                  {0.055639423f, -0.204011202f, 1.057148933f}};
constexpr std::array<float, 3> kWhite = {0.950428545f, 1.0f, 1.088900371f};  // XYZ of RGB (1, 1, 1)

constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f, kQf = 0.5f, kFeatureWidth = 0.082f;

using Vec3 = std::array<float, 3>;

Vec3 mul(const float m[3][3], const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

Vec3 rgbToYcxcz(const Vec3& rgb) {
  Vec3 xyz = mul(kToXyz, rgb);
  float x = xyz[0] / kWhite[0], y = xyz[1] / kWhite[1], z = xyz[2] / kWhite[2];
  return {116.0f * y - 16.0f, 500.0f * (x - y), 200.0f * (y - z)};
}

Vec3 ycxczToRgb(const Vec3& c) {
  float y = (c[0] + 16.0f) / 116.0f;
  float x = c[1] / 500.0f + y;
  float z = y - c[2] / 200.0f;
  return mul(kFromXyz, Vec3{x * kWhite[0], y * kWhite[1], z * kWhite[2]});
}

// CIELAB with the Hunt adjustment (a and b scaled by 0.01 L).
Vec3 rgbToHuntLab(const Vec3& rgb) {
  Vec3 xyz = mul(kToXyz, rgb);
  constexpr float delta = 6.0f / 29.0f;
  auto f = [&](float t) { return t > delta * delta * delta ? std::cbrt(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f; };
  float fx = f(xyz[0] / kWhite[0]), fy = f(xyz[1] / kWhite[1]), fz = f(xyz[2] / kWhite[2]);
  float L = 116.0f * fy - 16.0f;
  return {L, 0.01f * L * 500.0f * (fx - fy), 0.01f * L * 200.0f * (fy - fz)};
}

float hyab(const Vec3& a, const Vec3& b) {
  float da = a[1] - b[1], db = a[2] - b[2];
  return std::fabs(a[0] - b[0]) + std::sqrt(da * da + db * db);
}

// One plane of floats, width x height.
struct Plane {
  int w = 0, h = 0;
  std::vector<float> v;
  Plane(int width, int height) : w(width), h(height), v(static_cast<size_t>(width) * height) {}
  float& at(int x, int y) { return v[static_cast<size_t>(y) * w + x]; }
  float at(int x, int y) const { return v[static_cast<size_t>(y) * w + x]; }
};

// Separable convolution: kx along rows, then ky along columns; edge pixels repeat.
Plane convolve(const Plane& in, const std::vector<float>& kx, const std::vector<float>& ky, int jobs) {
  const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
  Plane tmp(in.w, in.h), out(in.w, in.h);
  parallelFor(static_cast<size_t>(in.h), jobs, [&](size_t yi) {
    int y = static_cast<int>(yi);
    for (int x = 0; x < in.w; ++x) {
      float s = 0;
      for (int i = -rx; i <= rx; ++i) s += kx[i + rx] * in.at(std::clamp(x + i, 0, in.w - 1), y);
      tmp.at(x, y) = s;
    }
  });
  parallelFor(static_cast<size_t>(in.h), jobs, [&](size_t yi) {
    int y = static_cast<int>(yi);
    for (int x = 0; x < in.w; ++x) {
      float s = 0;
      for (int j = -ry; j <= ry; ++j) s += ky[j + ry] * tmp.at(x, std::clamp(y + j, 0, in.h - 1));
      out.at(x, y) = s;
    }
  });
  return out;
}

// The contrast sensitivity filter of one opponent channel, as a sum of separable Gaussians:
// K(x, y) = sum_k a_k sqrt(pi / b_k) exp(-pi^2 (x^2 + y^2) / b_k), x, y in degrees, normalized to 1.
struct CsfChannel {
  float a1, b1, a2, b2;
};
constexpr CsfChannel kCsf[3] = {{1.0f, 0.0047f, 0.0f, 1e-5f}, {1.0f, 0.0053f, 0.0f, 1e-5f}, {34.1f, 0.04f, 13.5f, 0.025f}};

Plane csfFilter(const Plane& in, const CsfChannel& c, float ppd, int jobs) {
  const float max_b = 0.04f;  // the widest Gaussian of all three channels sets one radius for all
  const int r = static_cast<int>(std::ceil(3.0f * std::sqrt(max_b / (2.0f * kPi * kPi)) * ppd));
  const float dx = 1.0f / ppd;
  auto gauss = [&](float b) {
    std::vector<float> g(2 * r + 1);
    for (int i = -r; i <= r; ++i) g[i + r] = std::exp(-kPi * kPi * (i * dx) * (i * dx) / b);
    return g;
  };
  std::vector<float> g1 = gauss(c.b1), g2 = gauss(c.b2);
  float w1 = c.a1 * std::sqrt(kPi / c.b1), w2 = c.a2 * std::sqrt(kPi / c.b2);
  float s1 = 0, s2 = 0;
  for (int i = 0; i <= 2 * r; ++i) {
    s1 += g1[i];
    s2 += g2[i];
  }
  const float total = w1 * s1 * s1 + w2 * s2 * s2;
  Plane out = convolve(in, g1, g1, jobs);
  const float k1 = w1 / total;
  for (float& v : out.v) v *= k1;
  if (c.a2 != 0.0f) {
    Plane second = convolve(in, g2, g2, jobs);
    const float k2 = w2 / total;
    for (size_t i = 0; i < out.v.size(); ++i) out.v[i] += k2 * second.v[i];
  }
  return out;
}

// Edge (first derivative) or point (second derivative) detector of the normalized luminance:
// returns the magnitude sqrt(fx^2 + fy^2) per pixel.
Plane featureMagnitude(const Plane& y, float ppd, bool points, int jobs) {
  const float sd = 0.5f * kFeatureWidth * ppd;
  const int r = static_cast<int>(std::ceil(3.0f * sd));
  std::vector<float> h(2 * r + 1), k(2 * r + 1);
  float pos = 0, neg = 0, ksum = 0;
  for (int i = -r; i <= r; ++i) {
    float g = std::exp(-static_cast<float>(i * i) / (2.0f * sd * sd));
    float v = points ? (static_cast<float>(i * i) / (sd * sd) - 1.0f) * g : -static_cast<float>(i) * g;
    h[i + r] = v;
    k[i + r] = g;
    (v > 0 ? pos : neg) += std::fabs(v);
    ksum += g;
  }
  // Positive and negative weights are normalized separately (each sums to +-1 over the 2D kernel).
  for (float& v : h) v = v > 0 ? v / pos : v / neg;
  for (float& v : k) v /= ksum;
  Plane fx = convolve(y, h, k, jobs);
  Plane fy = convolve(y, k, h, jobs);
  for (size_t i = 0; i < fx.v.size(); ++i) fx.v[i] = std::sqrt(fx.v[i] * fx.v[i] + fy.v[i] * fy.v[i]);
  return fx;
}

void summarize(FlipResult& r) {
  if (r.map.empty()) return;
  double sum = 0;
  float mx = 0;
  for (float v : r.map) {
    sum += v;
    mx = std::max(mx, v);
  }
  r.mean = sum / static_cast<double>(r.map.size());
  r.max = mx;
  std::vector<float> sorted = r.map;
  size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(mid), sorted.end());
  r.median = sorted[mid];
  if (sorted.size() % 2 == 0) {  // the mean of the two middle values, as numpy's median
    r.median = 0.5 * (r.median + *std::max_element(sorted.begin(), sorted.begin() + static_cast<long>(mid)));
  }
}

std::vector<float> ldrMap(const std::vector<float>& reference, const std::vector<float>& test, int w, int h, float ppd,
                          int jobs) {
  const size_t n = static_cast<size_t>(w) * h;
  // Opponent planes (Y, Cx, Cz) of both images.
  std::array<Plane, 3> ref_o{Plane(w, h), Plane(w, h), Plane(w, h)};
  std::array<Plane, 3> test_o{Plane(w, h), Plane(w, h), Plane(w, h)};
  for (size_t i = 0; i < n; ++i) {
    auto clamp01 = [](float v) { return std::clamp(v, 0.0f, 1.0f); };
    Vec3 a = rgbToYcxcz({clamp01(reference[3 * i]), clamp01(reference[3 * i + 1]), clamp01(reference[3 * i + 2])});
    Vec3 b = rgbToYcxcz({clamp01(test[3 * i]), clamp01(test[3 * i + 1]), clamp01(test[3 * i + 2])});
    for (int c = 0; c < 3; ++c) {
      ref_o[c].v[i] = a[c];
      test_o[c].v[i] = b[c];
    }
  }
  std::array<Plane, 3> ref_f{csfFilter(ref_o[0], kCsf[0], ppd, jobs), csfFilter(ref_o[1], kCsf[1], ppd, jobs),
                             csfFilter(ref_o[2], kCsf[2], ppd, jobs)};
  std::array<Plane, 3> test_f{csfFilter(test_o[0], kCsf[0], ppd, jobs), csfFilter(test_o[1], kCsf[1], ppd, jobs),
                              csfFilter(test_o[2], kCsf[2], ppd, jobs)};
  // Normalized luminance for the feature pipeline.
  Plane ref_y(w, h), test_y(w, h);
  for (size_t i = 0; i < n; ++i) {
    ref_y.v[i] = (ref_o[0].v[i] + 16.0f) / 116.0f;
    test_y.v[i] = (test_o[0].v[i] + 16.0f) / 116.0f;
  }
  Plane ref_edges = featureMagnitude(ref_y, ppd, false, jobs), test_edges = featureMagnitude(test_y, ppd, false, jobs);
  Plane ref_points = featureMagnitude(ref_y, ppd, true, jobs), test_points = featureMagnitude(test_y, ppd, true, jobs);

  const float cmax = std::pow(hyab(rgbToHuntLab({0, 1, 0}), rgbToHuntLab({0, 0, 1})), kQc);
  const float cut = kPc * cmax;
  std::vector<float> map(n);
  for (size_t i = 0; i < n; ++i) {
    auto back = [](const std::array<Plane, 3>& p, size_t k) {
      Vec3 rgb = ycxczToRgb({p[0].v[k], p[1].v[k], p[2].v[k]});
      for (float& c : rgb) c = std::clamp(c, 0.0f, 1.0f);
      return rgbToHuntLab(rgb);
    };
    float e = std::pow(hyab(back(ref_f, i), back(test_f, i)), kQc);
    float color = e < cut ? (kPt / cut) * e : kPt + ((e - cut) / (cmax - cut)) * (1.0f - kPt);
    float feature = std::max(std::fabs(ref_edges.v[i] - test_edges.v[i]), std::fabs(ref_points.v[i] - test_points.v[i]));
    feature = std::pow(feature / std::numbers::sqrt2_v<float>, kQf);
    map[i] = std::pow(color, 1.0f - feature);
  }
  return map;
}

// Tone curves as rational functions (k0 x^2 + k1 x + k2) / (k3 x^2 + k4 x + k5) per channel; Reinhard
// instead divides the color by 1 + its luminance (its coefficients only serve to find x85).
struct ToneCurve {
  float k[6];
  bool reinhard = false;
  float operator()(float x) const { return (k[0] * x * x + k[1] * x + k[2]) / (k[3] * x * x + k[4] * x + k[5]); }
  void apply(const float* in, float scale, float* out) const {
    if (reinhard) {
      float l = 1.0f + scale * (0.2126f * in[0] + 0.7152f * in[1] + 0.0722f * in[2]);
      for (int c = 0; c < 3; ++c) out[c] = std::clamp(scale * in[c] / l, 0.0f, 1.0f);
    } else {
      for (int c = 0; c < 3; ++c) out[c] = std::clamp((*this)(scale * in[c]), 0.0f, 1.0f);
    }
  }
};

ToneCurve toneCurve(const std::string& name) {
  if (name == "reinhard") return {{0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f}, true};
  if (name == "hable") return {{0.231683f, 0.013791f, 0.0f, 0.18f, 0.3f, 0.018f}};
  // ACES (Narkowicz's fit) with its 0.6 pre-exposure cancelled.
  return {{0.6f * 0.6f * 2.51f, 0.6f * 0.03f, 0.0f, 0.6f * 0.6f * 2.43f, 0.6f * 0.59f, 0.14f}};
}

}  // namespace

std::vector<float> linearRgb(const Image& image, bool srgb_encoded) {
  auto r = image.channelIndex("R"), g = image.channelIndex("G"), b = image.channelIndex("B");
  auto y = image.channelIndex("Y");
  std::vector<float> out(image.pixelCount() * 3);
  const size_t nc = image.channelCount();
  for (size_t p = 0; p < image.pixelCount(); ++p) {
    for (int c = 0; c < 3; ++c) {
      std::optional<size_t> src = (r && g && b) ? std::optional<size_t>(c == 0 ? *r : c == 1 ? *g : *b)
                                                : (y ? y : std::optional<size_t>(std::min<size_t>(c, nc - 1)));
      float v = image.pixels[p * nc + *src];
      if (srgb_encoded) v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
      out[p * 3 + c] = v;
    }
  }
  return out;
}

FlipResult flipLdr(const std::vector<float>& reference, const std::vector<float>& test, int width, int height,
                   const FlipOptions& options) {
  FlipResult r;
  r.width = width;
  r.height = height;
  r.map = ldrMap(reference, test, width, height, static_cast<float>(options.ppd), options.jobs);
  summarize(r);
  return r;
}

FlipResult flipHdr(const std::vector<float>& reference, const std::vector<float>& test, int width, int height,
                   const FlipOptions& options) {
  FlipResult r;
  r.hdr = true;
  r.width = width;
  r.height = height;
  const ToneCurve curve = toneCurve(options.tonemapper);
  // x85: the input the tone curve maps to 0.85, the larger root of (k0 - t k3) x^2 + (k1 - t k4) x + (k2 - t k5).
  const float t = 0.85f;
  const float qa = curve.k[0] - t * curve.k[3], qb = curve.k[1] - t * curve.k[4], qc = curve.k[2] - t * curve.k[5];
  float x85;
  if (qa == 0.0f) {
    x85 = -qc / qb;
  } else {
    float d1 = -0.5f * (qb / qa), d2 = std::sqrt(d1 * d1 - qc / qa);
    x85 = d1 + d2;
  }
  const size_t n = static_cast<size_t>(width) * height;
  std::vector<float> lum(n);
  for (size_t i = 0; i < n; ++i) {
    lum[i] = 0.2126f * reference[3 * i] + 0.7152f * reference[3 * i + 1] + 0.0722f * reference[3 * i + 2];
  }
  std::sort(lum.begin(), lum.end());
  const float ymax = lum.back();
  const float ymedian = lum[n / 2];  // the upper median, as flip-evaluator 1.7 takes it
  // A black reference has no exposure range; a mostly black one uses its darkest lit pixel.
  float ylow = ymedian;
  if (ylow <= 0.0f) {
    auto lit = std::upper_bound(lum.begin(), lum.end(), 0.0f);
    ylow = lit != lum.end() ? *lit : 1.0f;
  }
  r.start_exposure = ymax > 0 ? std::log2(x85 / ymax) : 0.0;
  r.stop_exposure = ymax > 0 ? std::log2(x85 / ylow) : 0.0;
  r.exposures = static_cast<int>(std::max(2.0, std::ceil(r.stop_exposure - r.start_exposure)));
  const double step = (r.stop_exposure - r.start_exposure) / (r.exposures - 1);
  r.map.assign(n, 0.0f);
  std::vector<float> ref_ldr(3 * n), test_ldr(3 * n);
  for (int e = 0; e < r.exposures; ++e) {
    const float scale = static_cast<float>(std::exp2(r.start_exposure + e * step));
    for (size_t i = 0; i < n; ++i) {
      curve.apply(&reference[3 * i], scale, &ref_ldr[3 * i]);
      curve.apply(&test[3 * i], scale, &test_ldr[3 * i]);
    }
    std::vector<float> m = ldrMap(ref_ldr, test_ldr, width, height, static_cast<float>(options.ppd), options.jobs);
    for (size_t i = 0; i < n; ++i) r.map[i] = std::max(r.map[i], m[i]);
  }
  summarize(r);
  return r;
}

Image flipColorMap(const FlipResult& flip) {
  // Nine samples of matplotlib's magma (sRGB), interpolated linearly.
  static const float kMagma[9][3] = {{0.001f, 0.000f, 0.014f}, {0.113f, 0.065f, 0.277f}, {0.317f, 0.072f, 0.485f},
                                     {0.513f, 0.126f, 0.508f}, {0.716f, 0.215f, 0.475f}, {0.904f, 0.308f, 0.412f},
                                     {0.987f, 0.536f, 0.382f}, {0.997f, 0.760f, 0.532f}, {0.987f, 0.991f, 0.750f}};
  Image out;
  out.width = flip.width;
  out.height = flip.height;
  out.channels = {"R", "G", "B"};
  out.pixel_type = "uint8";
  out.pixels.resize(flip.map.size() * 3);
  for (size_t i = 0; i < flip.map.size(); ++i) {
    float t = std::clamp(flip.map[i], 0.0f, 1.0f) * 8.0f;
    int k = std::min(static_cast<int>(t), 7);
    float f = t - static_cast<float>(k);
    for (int c = 0; c < 3; ++c) out.pixels[3 * i + c] = kMagma[k][c] * (1 - f) + kMagma[k + 1][c] * f;
  }
  return out;
}

}  // namespace dusk::diff
