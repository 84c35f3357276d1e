// Image comparison; see compare.h. The thresholds and figures are OpenImageIO's idiff's
// (OpenImageIO documentation, "idiff: Image Difference Checker").
#include "dusk/diff/compare.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dusk/parallel.h"

namespace dusk::diff {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kWarn:
      return "WARN";
    case Verdict::kFail:
      return "FAIL";
  }
  return "?";
}

namespace {

// The channels to compare and their indices in a and b; empty with problems on a mismatch.
struct ChannelPlan {
  std::vector<std::string> names;
  std::vector<size_t> in_a;
  std::vector<size_t> in_b;
  std::optional<size_t> alpha_a;
  std::optional<size_t> alpha_b;
};

ChannelPlan planChannels(const Image& a, const Image& b, const CompareOptions& options, std::vector<std::string>& problems) {
  ChannelPlan plan;
  std::vector<std::string> wanted = options.channels;
  if (wanted.empty()) {
    std::set<std::string> sa(a.channels.begin(), a.channels.end());
    std::set<std::string> sb(b.channels.begin(), b.channels.end());
    if (sa != sb) {
      problems.push_back(fmt::format("channel mismatch: A has {} ({}), B has {} ({})", a.channels.size(),
                                     fmt::join(a.channels, ","), b.channels.size(), fmt::join(b.channels, ",")));
      return plan;
    }
    wanted = a.channels;
  }
  for (const std::string& name : wanted) {
    auto ia = a.channelIndex(name);
    auto ib = b.channelIndex(name);
    if (!ia || !ib) {
      problems.push_back(fmt::format("channel {} is missing in {} (A has {}, B has {})", name, !ia ? "A" : "B",
                                     fmt::join(a.channels, ","), fmt::join(b.channels, ",")));
      continue;
    }
    if (options.alpha == AlphaMode::kIgnore && name == "A") continue;
    plan.names.push_back(name);
    plan.in_a.push_back(*ia);
    plan.in_b.push_back(*ib);
  }
  if (!problems.empty()) plan.names.clear();
  if (options.alpha == AlphaMode::kPremultiply) {
    plan.alpha_a = a.channelIndex("A");
    plan.alpha_b = b.channelIndex("A");
  }
  return plan;
}

// Value of channel `ch` (index into the plan) of image img at pixel index p, scaled and premultiplied.
inline double valueAt(const Image& img, size_t p, size_t index, std::optional<size_t> alpha, bool is_alpha, double scale) {
  const float* px = img.pixels.data() + p * img.channels.size();
  double v = px[index];
  if (alpha && !is_alpha) v *= px[*alpha];
  return v * scale;
}

}  // namespace

CompareResult compareImages(const Image& a, const Image& b, const CompareOptions& options) {
  CompareResult r;
  r.width = a.width;
  r.height = a.height;
  if (a.width != b.width || a.height != b.height) {
    r.comparable = false;
    r.problems.push_back(fmt::format("size mismatch: A is {}x{}, B is {}x{}", a.width, a.height, b.width, b.height));
  }
  ChannelPlan plan = planChannels(a, b, options, r.problems);
  if (!r.comparable || !r.problems.empty() || plan.names.empty()) {
    if (r.problems.empty()) r.problems.push_back("no channels to compare");
    r.comparable = false;
    r.verdict = Verdict::kFail;
    return r;
  }
  r.channels = plan.names;
  const size_t nc = plan.names.size();
  r.pixels = a.pixelCount();
  r.per_channel.resize(nc);
  for (size_t c = 0; c < nc; ++c) r.per_channel[c].name = plan.names[c];
  const CompareThresholds& t = options.thresholds;

  // Each row is accumulated on its own, then rows are merged in order: the sums are the same
  // whatever the number of threads.
  struct RowStats {
    std::vector<double> sum, sum_sq, max;
    std::vector<size_t> count, nonfinite, max_pixel;
    double peak = 0, row_max = 0;
    size_t row_max_pixel = 0, row_max_channel = 0;
    size_t nwarn = 0, nfail = 0, nonfinite_a = 0, nonfinite_b = 0, nonfinite_pixels = 0;
  };
  std::vector<RowStats> rows(static_cast<size_t>(a.height));
  std::vector<bool> is_alpha(nc);
  for (size_t c = 0; c < nc; ++c) is_alpha[c] = plan.names[c] == "A";
  const size_t width = static_cast<size_t>(a.width);
  parallelFor(rows.size(), options.jobs, [&](size_t y) {
    RowStats& s = rows[y];
    s.sum.assign(nc, 0.0);
    s.sum_sq.assign(nc, 0.0);
    s.max.assign(nc, 0.0);
    s.count.assign(nc, 0);
    s.nonfinite.assign(nc, 0);
    s.max_pixel.assign(nc, y * width);
    s.row_max_pixel = y * width;
    const size_t nca = a.channels.size(), ncb = b.channels.size();
    const float* pa = a.pixels.data() + y * width * nca;
    const float* pb = b.pixels.data() + y * width * ncb;
    const bool plain = !plan.alpha_a && !plan.alpha_b && options.scale == 1.0;
    const double warn = t.warn, fail = t.fail;
    for (size_t i = 0; i < width; ++i, pa += nca, pb += ncb) {
      const size_t p = y * width + i;
      bool warned = false, failed = false, nonfinite_a = false, nonfinite_b = false, nonfinite_differs = false;
      for (size_t c = 0; c < nc; ++c) {
        double va, vb;
        if (plain) {
          va = pa[plan.in_a[c]];
          vb = pb[plan.in_b[c]];
        } else {
          va = valueAt(a, p, plan.in_a[c], plan.alpha_a, is_alpha[c], options.scale);
          vb = valueAt(b, p, plan.in_b[c], plan.alpha_b, is_alpha[c], options.scale);
        }
        const bool fa = std::isfinite(va), fb = std::isfinite(vb);
        if (!fa || !fb) [[unlikely]] {
          nonfinite_a |= !fa;
          nonfinite_b |= !fb;
          ++s.nonfinite[c];
          bool same = (std::isnan(va) && std::isnan(vb)) || (std::isinf(va) && std::isinf(vb) && va == vb);
          if (!same) nonfinite_differs = true;
          continue;
        }
        s.peak = std::max(s.peak, std::max(va, vb));
        const double e = std::fabs(va - vb);
        s.sum[c] += e;
        s.sum_sq[c] += e * e;
        ++s.count[c];
        if (e > s.max[c]) [[unlikely]] {
          s.max[c] = e;
          s.max_pixel[c] = p;
          if (e > s.row_max) {  // the first pixel with the largest error, as idiff reports it
            s.row_max = e;
            s.row_max_pixel = p;
            s.row_max_channel = c;
          }
        }
        warned |= e > warn;
        failed |= e > fail;
      }
      s.nonfinite_a += nonfinite_a;
      s.nonfinite_b += nonfinite_b;
      if (nonfinite_differs) [[unlikely]] {
        ++s.nonfinite_pixels;
        warned = failed = true;
      }
      s.nwarn += warned;
      s.nfail += failed;
    }
  });

  std::vector<double> sum(nc, 0.0), sum_sq(nc, 0.0);
  std::vector<size_t> finite_count(nc, 0);
  size_t max_pixel = 0;
  double peak = 0;  // the largest finite value of either image, for PSNR
  r.max_channel = plan.names[0];
  for (const RowStats& s : rows) {
    for (size_t c = 0; c < nc; ++c) {
      sum[c] += s.sum[c];
      sum_sq[c] += s.sum_sq[c];
      finite_count[c] += s.count[c];
      ChannelResult& cr = r.per_channel[c];
      cr.nonfinite += s.nonfinite[c];
      if (s.max[c] > cr.max) {
        cr.max = s.max[c];
        cr.max_x = static_cast<int>(s.max_pixel[c] % width);
        cr.max_y = static_cast<int>(s.max_pixel[c] / width);
      }
    }
    if (s.row_max > r.max) {
      r.max = s.row_max;
      max_pixel = s.row_max_pixel;
      r.max_channel = plan.names[s.row_max_channel];
    }
    peak = std::max(peak, s.peak);
    r.nwarn += s.nwarn;
    r.nfail += s.nfail;
    r.nonfinite_a += s.nonfinite_a;
    r.nonfinite_b += s.nonfinite_b;
    r.nonfinite_pixels += s.nonfinite_pixels;
  }

  double total = 0, total_sq = 0;
  size_t count = 0;
  for (size_t c = 0; c < nc; ++c) {
    ChannelResult& cr = r.per_channel[c];
    if (finite_count[c]) {
      cr.mean = sum[c] / static_cast<double>(finite_count[c]);
      cr.rms = std::sqrt(sum_sq[c] / static_cast<double>(finite_count[c]));
    }
    total += sum[c];
    total_sq += sum_sq[c];
    count += finite_count[c];
  }
  if (count) {
    r.mean = total / static_cast<double>(count);
    r.rms = std::sqrt(total_sq / static_cast<double>(count));
  }
  r.psnr = r.rms > 0 ? 20.0 * std::log10(std::max(1.0, peak) / r.rms) : std::numeric_limits<double>::infinity();
  r.max_x = static_cast<int>(max_pixel % static_cast<size_t>(a.width));
  r.max_y = static_cast<int>(max_pixel / static_cast<size_t>(a.width));
  for (size_t c = 0; c < nc; ++c) {
    r.max_a.push_back(a.pixels[max_pixel * a.channels.size() + plan.in_a[c]]);
    r.max_b.push_back(b.pixels[max_pixel * b.channels.size() + plan.in_b[c]]);
  }

  r.peak = peak;
  judge(r, t);
  return r;
}

void judge(CompareResult& r, const CompareThresholds& t) {
  r.problems.clear();
  const double npels = static_cast<double>(r.pixels);
  if (r.nonfinite_pixels > 0) {
    r.problems.push_back(fmt::format("{} pixels have NaN or Inf values that differ (A: {} non-finite pixels, B: {})",
                                     r.nonfinite_pixels, r.nonfinite_a, r.nonfinite_b));
  }
  if (static_cast<double>(r.nfail) > t.failpercent / 100.0 * npels) {
    r.problems.push_back(fmt::format("{} pixels ({:.3g}%) over the fail threshold {}, more than the {}% allowed", r.nfail,
                                     r.failPercent(), t.fail, t.failpercent));
  }
  if (r.max > t.hardfail) r.problems.push_back(fmt::format("max error {:.6g} over the hardfail threshold {}", r.max, t.hardfail));
  if (!r.problems.empty()) {
    r.verdict = Verdict::kFail;
    return;
  }
  if (static_cast<double>(r.nwarn) > t.warnpercent / 100.0 * npels) {
    r.problems.push_back(fmt::format("{} pixels ({:.3g}%) over the warn threshold {}, more than the {}% allowed", r.nwarn,
                                     r.warnPercent(), t.warn, t.warnpercent));
  }
  if (r.max > t.hardwarn) r.problems.push_back(fmt::format("max error {:.6g} over the hardwarn threshold {}", r.max, t.hardwarn));
  r.verdict = r.problems.empty() ? Verdict::kPass : Verdict::kWarn;
}

CompareResult combineParts(const std::vector<CompareResult>& parts, const std::vector<std::string>& names,
                           const CompareThresholds& t) {
  CompareResult r;
  if (parts.empty()) return r;
  double sum = 0, sum_sq = 0, values = 0, peak = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const CompareResult& p = parts[i];
    if (!p.comparable) {
      r = p;
      r.comparable = false;
      r.max_part = names[i];
      for (std::string& problem : r.problems) problem = fmt::format("part {}: {}", names[i], problem);
      r.verdict = Verdict::kFail;
      return r;
    }
    const double n = static_cast<double>(p.pixels * p.channels.size());
    sum += p.mean * n;
    sum_sq += p.rms * p.rms * n;
    values += n;
    peak = std::max(peak, p.peak);
    r.pixels += p.pixels;
    r.nwarn += p.nwarn;
    r.nfail += p.nfail;
    r.nonfinite_a += p.nonfinite_a;
    r.nonfinite_b += p.nonfinite_b;
    r.nonfinite_pixels += p.nonfinite_pixels;
    if (i == 0 || p.max > r.max) {
      r.max = p.max;
      r.max_x = p.max_x;
      r.max_y = p.max_y;
      r.max_channel = p.max_channel;
      r.max_a = p.max_a;
      r.max_b = p.max_b;
      r.max_part = names[i];
    }
  }
  r.width = parts[0].width;
  r.height = parts[0].height;
  r.channels = parts[0].channels;
  r.mean = values > 0 ? sum / values : 0;
  r.rms = values > 0 ? std::sqrt(sum_sq / values) : 0;
  r.peak = peak;
  r.psnr = r.rms > 0 ? 20.0 * std::log10(std::max(1.0, peak) / r.rms) : std::numeric_limits<double>::infinity();
  judge(r, t);
  return r;
}

Image differenceImage(const Image& a, const Image& b, const CompareOptions& options, double scale) {
  std::vector<std::string> problems;
  ChannelPlan plan = planChannels(a, b, options, problems);
  Image out;
  if (a.width != b.width || a.height != b.height || plan.names.empty()) return out;
  out.width = a.width;
  out.height = a.height;
  out.channels = plan.names;
  const size_t nc = plan.names.size();
  out.pixels.resize(a.pixelCount() * nc);
  double max = 0;
  for (size_t p = 0; p < a.pixelCount(); ++p) {
    for (size_t c = 0; c < nc; ++c) {
      bool is_alpha = plan.names[c] == "A";
      double va = valueAt(a, p, plan.in_a[c], plan.alpha_a, is_alpha, options.scale);
      double vb = valueAt(b, p, plan.in_b[c], plan.alpha_b, is_alpha, options.scale);
      double e = std::fabs(va - vb);
      if (!std::isfinite(e)) e = -1;  // marked, resolved below
      else max = std::max(max, e);
      out.pixels[p * nc + c] = static_cast<float>(e);
    }
  }
  double k = scale > 0 ? scale : (max > 0 ? 1.0 / max : 1.0);
  for (float& v : out.pixels) v = v < 0 ? static_cast<float>(scale > 0 ? scale : 1.0) : static_cast<float>(v * k);
  return out;
}

}  // namespace dusk::diff
