// dusk diff A B: compare two images, two frame sequences or two directories (see dusk/diff/compare.h).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "commands.h"
#include "dusk/atomic_file.h"
#include "dusk/diff/compare.h"
#include "dusk/diff/flip.h"
#include "dusk/error.h"
#include "dusk/frames.h"
#include "dusk/io/exr_io.h"
#include "dusk/io/image_io.h"
#include "dusk/parallel.h"

namespace dusk::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDiffHelp = R"(Thresholds (OpenImageIO idiff semantics; errors are |A - B| per channel, after --scale):
  a pixel FAILS when any compared channel's error exceeds --fail, and WARNS when any exceeds --warn.
  FAIL  if more than --failpercent percent of the pixels fail, or any error exceeds --hardfail,
        or the sizes or channels differ, or NaN/Inf values differ, or a file is missing,
        or (with --metric flip) the mean FLIP error exceeds --flip-fail;
  WARN  else if more than --warnpercent percent of the pixels warn, or any error exceeds --hardwarn
        (also when no pixel fails);
  PASS  otherwise.
Exit: 0 PASS or WARN, 3 FAIL, 1 unreadable input, 2 usage error.
A and B: two image files (EXR, PNG, TIFF, JPEG, ...), two frame patterns with #### or %04d
(renders/a.####.exr ref/a.####.exr, frames from --frames A-B or found on disk), or two directories
(image files matched by relative path; a file present on one side only is a failure).)";

// Frame numbers of files on disk matching the pattern.
std::set<long> framesOnDisk(const FramePattern& f) {
  std::set<long> out;
  fs::path pattern_path(f.prefix + "0" + f.suffix);
  fs::path dir = pattern_path.parent_path().empty() ? fs::path(".") : pattern_path.parent_path();
  std::string name_prefix = fs::path(f.prefix).filename().string();
  if (!f.prefix.empty() && (f.prefix.back() == '/')) name_prefix.clear();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::string name = e.path().filename().string();
    if (name.size() <= name_prefix.size() + f.suffix.size() || name.rfind(name_prefix, 0) != 0 ||
        name.substr(name.size() - f.suffix.size()) != f.suffix) {
      continue;
    }
    std::string digits = name.substr(name_prefix.size(), name.size() - name_prefix.size() - f.suffix.size());
    if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    if (f.width > 0 && static_cast<int>(digits.size()) != f.width) continue;
    out.insert(std::stol(digits));
  }
  return out;
}

bool isImageName(const fs::path& p) {
  static const std::set<std::string> kExt = {".exr", ".png", ".tif", ".tiff", ".jpg", ".jpeg", ".hdr", ".bmp", ".tga"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return kExt.count(ext) > 0;
}

std::set<std::string> imagesUnder(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    if (e.is_regular_file() && isImageName(e.path()) && name[0] != '.') out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

struct PairResult {
  std::string name;  // frame file name or relative path, for lists
  fs::path a, b;
  std::string missing;  // "A" or "B" when the file is absent on that side
  std::string error;    // unreadable input
  diff::CompareResult compare;
  std::vector<std::pair<std::string, diff::CompareResult>> parts;  // multi-part EXRs, per part
  std::string note;
  std::optional<diff::FlipResult> flip;
  diff::Verdict verdict = diff::Verdict::kPass;
  std::vector<std::string> problems;
  double seconds = 0;
};

struct Job {
  const DiffOptions& options;
  diff::CompareOptions compare;
  int flip_jobs = 1;
};

bool isHdrInput(const Image& img) { return img.pixel_type == "half" || img.pixel_type == "float"; }

void writeDiffImage(const fs::path& out, const Image& a, const Image& b, const PairResult& r, const Job& job) {
  Image img;
  if (r.flip) {
    std::string ext = out.extension().string();
    if (ext == ".exr") {
      img.width = r.flip->width;
      img.height = r.flip->height;
      img.channels = {"Y"};
      img.pixels = r.flip->map;
    } else {
      img = diff::flipColorMap(*r.flip);
    }
  } else {
    img = diff::differenceImage(a, b, job.compare, job.options.out_scale);
    if (out.extension() != ".exr") {
      // 8/16-bit formats: RGB (or the single channel) of the difference, no alpha.
      std::vector<std::string> keep;
      for (const char* c : {"R", "G", "B"}) {
        if (img.channelIndex(c)) keep.push_back(c);
      }
      if (keep.empty()) keep = {img.channels[0]};
      Image rgb;
      rgb.width = img.width;
      rgb.height = img.height;
      rgb.channels = keep;
      for (size_t p = 0; p < img.pixelCount(); ++p) {
        for (const std::string& c : keep) rgb.pixels.push_back(img.at(static_cast<int>(p % img.width), static_cast<int>(p / img.width), *img.channelIndex(c)));
      }
      img = std::move(rgb);
    }
  }
  if (img.pixels.empty()) return;  // nothing comparable
  io::ImageWriteOptions w;
  w.bits = out.extension() == ".exr" ? 16 : 8;
  io::writeImage(out, img, w);
}

// Multi-part EXRs (volume slices, mip levels, material layers): part by part, combined.
void compareParts(const Job& job, PairResult& r, const std::optional<fs::path>& out) {
  auto fa = std::async(std::launch::async, [&] { return io::readExrParts(r.a); });
  std::vector<io::ExrPart> pb = io::readExrParts(r.b);
  std::vector<io::ExrPart> pa = fa.get();
  std::vector<std::string> na, nb;
  for (const auto& p : pa) na.push_back(p.name);
  for (const auto& p : pb) nb.push_back(p.name);
  if (na != nb) {
    r.compare.comparable = false;
    r.verdict = diff::Verdict::kFail;
    r.problems.push_back(fmt::format("part mismatch: A has {} parts ({}), B has {} ({})", na.size(), fmt::join(na, ","), nb.size(), fmt::join(nb, ",")));
    return;
  }
  std::vector<diff::CompareResult> results;
  for (size_t i = 0; i < pa.size(); ++i) {
    results.push_back(diff::compareImages(pa[i].image, pb[i].image, job.compare));
    r.parts.emplace_back(na[i], results.back());
  }
  r.compare = diff::combineParts(results, na, job.options.thresholds);
  r.verdict = r.compare.verdict;
  r.problems = r.compare.problems;
  if (job.options.flip) r.note = fmt::format("FLIP skipped: it compares single-part images, this file has {} parts", pa.size());
  if (out && r.compare.comparable) {
    if (out->extension() == ".exr") {
      std::vector<io::ExrPart> diffs;
      for (size_t i = 0; i < pa.size(); ++i) diffs.push_back({na[i], diff::differenceImage(pa[i].image, pb[i].image, job.compare, job.options.out_scale)});
      io::ExrOptions half;
      half.half = true;
      AtomicFile file(*out);
      io::writeExrPartsDirect(file.tempPath(), diffs, half);
      file.commit();
    } else {
      PairResult first = r;
      writeDiffImage(*out, pa[0].image, pb[0].image, first, job);
    }
  }
}

PairResult comparePair(const Job& job, const std::string& name, const fs::path& a, const fs::path& b,
                       const std::optional<fs::path>& out) {
  auto start = std::chrono::steady_clock::now();
  PairResult r;
  r.name = name;
  r.a = a;
  r.b = b;
  std::error_code ec;
  bool has_a = fs::exists(a, ec), has_b = fs::exists(b, ec);
  if (!has_a || !has_b) {
    r.missing = !has_a ? "A" : "B";
    r.verdict = diff::Verdict::kFail;
    r.problems.push_back(fmt::format("missing in {}: {}", r.missing, (!has_a ? a : b).string()));
    return r;
  }
  try {
    if (io::isExrFile(a) && io::isExrFile(b) && (io::inspectExr(a).size() > 1 || io::inspectExr(b).size() > 1)) {
      compareParts(job, r, out);
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return r;
    }
  } catch (const Error& e) {
    r.error = e.what();
    r.verdict = diff::Verdict::kFail;
    r.problems.push_back(r.error);
    return r;
  }
  Image ia, ib;
  try {
    auto fa = std::async(std::launch::async, [&] { return io::readImage(a); });
    ib = io::readImage(b);
    ia = fa.get();
  } catch (const Error& e) {
    r.error = e.what();
    r.verdict = diff::Verdict::kFail;
    r.problems.push_back(r.error);
    return r;
  }
  r.compare = diff::compareImages(ia, ib, job.compare);
  r.verdict = r.compare.verdict;
  r.problems = r.compare.problems;
  const DiffOptions& o = job.options;
  if (o.flip && r.compare.comparable) {
    bool hdr = o.flip_mode == "hdr" || (o.flip_mode == "auto" && isHdrInput(ia));
    diff::FlipOptions fo;
    fo.ppd = o.ppd;
    fo.tonemapper = o.tonemapper;
    fo.jobs = job.flip_jobs;
    std::vector<float> ra = diff::linearRgb(ia, !isHdrInput(ia)), rb = diff::linearRgb(ib, !isHdrInput(ib));
    if (job.compare.scale != 1.0) {
      for (float& v : ra) v = static_cast<float>(v * job.compare.scale);
      for (float& v : rb) v = static_cast<float>(v * job.compare.scale);
    }
    // B is the reference (the golden), A the test image.
    r.flip = hdr ? diff::flipHdr(rb, ra, ia.width, ia.height, fo) : diff::flipLdr(rb, ra, ia.width, ia.height, fo);
    if (r.flip->mean > o.flip_fail) {
      r.verdict = diff::Verdict::kFail;
      r.problems.push_back(fmt::format("mean FLIP {:.5f} over --flip-fail {}", r.flip->mean, o.flip_fail));
    }
  }
  if (out) writeDiffImage(*out, ia, ib, r, job);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

nlohmann::json toJson(const PairResult& r) {
  nlohmann::json j = {{"name", r.name}, {"a", r.a.string()}, {"b", r.b.string()}, {"verdict", diff::verdictName(r.verdict)},
                      {"problems", r.problems}, {"seconds", r.seconds}};
  if (!r.missing.empty()) j["missing_in"] = r.missing;
  if (!r.error.empty()) j["error"] = r.error;
  const diff::CompareResult& c = r.compare;
  if (r.missing.empty() && r.error.empty() && c.comparable) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(v > 0 ? "inf" : "-inf"); };
    nlohmann::json per = nlohmann::json::array();
    for (const diff::ChannelResult& ch : c.per_channel) {
      per.push_back({{"channel", ch.name}, {"mean", ch.mean}, {"rms", ch.rms}, {"max", ch.max}, {"max_x", ch.max_x},
                     {"max_y", ch.max_y}, {"nonfinite", ch.nonfinite}});
    }
    j["width"] = c.width;
    j["height"] = c.height;
    j["channels"] = c.channels;
    j["mean"] = c.mean;
    j["rms"] = c.rms;
    j["psnr"] = num(c.psnr);
    j["max"] = {{"error", c.max}, {"x", c.max_x}, {"y", c.max_y}, {"channel", c.max_channel}, {"a", c.max_a}, {"b", c.max_b}};
    if (!c.max_part.empty()) j["max"]["part"] = c.max_part;
    j["pixels"] = c.pixels;
    j["warn_pixels"] = c.nwarn;
    j["warn_percent"] = c.warnPercent();
    j["fail_pixels"] = c.nfail;
    j["fail_percent"] = c.failPercent();
    j["nonfinite"] = {{"a_pixels", c.nonfinite_a}, {"b_pixels", c.nonfinite_b}, {"differing_pixels", c.nonfinite_pixels}};
    j["per_channel"] = per;
  }
  if (!r.parts.empty()) {
    j["parts"] = nlohmann::json::array();
    for (const auto& [name, pc] : r.parts) {
      j["parts"].push_back({{"name", name}, {"verdict", diff::verdictName(pc.verdict)}, {"mean", pc.mean}, {"max", pc.max},
                            {"fail_pixels", pc.nfail}, {"warn_pixels", pc.nwarn}});
    }
  }
  if (!r.note.empty()) j["note"] = r.note;
  if (r.flip) {
    j["flip"] = {{"mode", r.flip->hdr ? "hdr" : "ldr"}, {"mean", r.flip->mean}, {"median", r.flip->median}, {"max", r.flip->max}};
    if (r.flip->hdr) {
      j["flip"]["start_exposure"] = r.flip->start_exposure;
      j["flip"]["stop_exposure"] = r.flip->stop_exposure;
      j["flip"]["exposures"] = r.flip->exposures;
    }
  }
  return j;
}

std::string valuesText(const std::vector<float>& v) { return fmt::format("({:.6g})", fmt::join(v, ", ")); }

std::string detailText(const PairResult& r, const DiffOptions& o) {
  std::string s = fmt::format("{}: {} vs {}\n", diff::verdictName(r.verdict), r.a.string(), r.b.string());
  const diff::CompareResult& c = r.compare;
  if (r.missing.empty() && r.error.empty() && c.comparable) {
    const diff::CompareThresholds& t = o.thresholds;
    s += fmt::format("  {}x{}, channels {}\n", c.width, c.height, fmt::join(c.channels, ","));
    s += fmt::format("  mean error {:.6g}, RMS {:.6g}, PSNR {}\n", c.mean, c.rms,
                     std::isfinite(c.psnr) ? fmt::format("{:.2f} dB", c.psnr) : "inf");
    s += fmt::format("  max error {:.6g} at ({}, {}){} channel {}: A {} vs B {}\n", c.max, c.max_x, c.max_y,
                     c.max_part.empty() ? "" : fmt::format(" of part {}", c.max_part), c.max_channel, valuesText(c.max_a), valuesText(c.max_b));
    if (!r.parts.empty()) s += fmt::format("  {} parts, compared as one image\n", r.parts.size());
    s += fmt::format("  {} pixels ({:.3g}%) over warn {}, {} pixels ({:.3g}%) over fail {}\n", c.nwarn, c.warnPercent(),
                     t.warn, c.nfail, c.failPercent(), t.fail);
    if (c.nonfinite_a || c.nonfinite_b) {
      s += fmt::format("  NaN/Inf: {} pixels in A, {} in B, {} differing\n", c.nonfinite_a, c.nonfinite_b, c.nonfinite_pixels);
    }
    if (c.per_channel.size() > 1) {
      for (const diff::ChannelResult& ch : c.per_channel) {
        s += fmt::format("    {:<4} mean {:.6g}, RMS {:.6g}, max {:.6g} at ({}, {}){}\n", ch.name, ch.mean, ch.rms, ch.max,
                         ch.max_x, ch.max_y, ch.nonfinite ? fmt::format(", {} NaN/Inf", ch.nonfinite) : "");
      }
    }
  }
  if (r.flip) {
    s += fmt::format("  FLIP ({}, {:.2f} ppd): mean {:.6f}, median {:.6f}, max {:.6f}\n", r.flip->hdr ? "HDR" : "LDR", o.ppd,
                     r.flip->mean, r.flip->median, r.flip->max);
  }
  if (!r.note.empty()) s += fmt::format("  {}\n", r.note);
  for (const std::string& p : r.problems) s += fmt::format("  {}: {}\n", diff::verdictName(r.verdict), p);
  return s;
}

std::string lineText(const PairResult& r) {
  if (!r.missing.empty()) return fmt::format("{:<4}  {}  (missing in {})\n", "FAIL", r.name, r.missing);
  if (!r.error.empty()) return fmt::format("{:<4}  {}  ({})\n", "FAIL", r.name, r.error);
  const diff::CompareResult& c = r.compare;
  if (!c.comparable) return fmt::format("{:<4}  {}  ({})\n", diff::verdictName(r.verdict), r.name, fmt::join(r.problems, "; "));
  return fmt::format("{:<4}  {}  mean {:.3g}  max {:.3g}  fail {} px ({:.3g}%){}\n", diff::verdictName(r.verdict), r.name, c.mean,
                     c.max, c.nfail, c.failPercent(), r.flip ? fmt::format("  FLIP mean {:.4f}", r.flip->mean) : "");
}

}  // namespace

void addDiffCommand(CLI::App& app, DiffOptions& o) {
  CLI::App* cmd = app.add_subcommand("diff", "compare two images, frame sequences or directories with thresholds (exit 3 on FAIL)");
  cmd->footer(kDiffHelp);
  cmd->add_option("a", o.a, "the image, pattern or directory under test")->required();
  cmd->add_option("b", o.b, "the reference image, pattern or directory")->required();
  constexpr double kHuge = 1e300;
  cmd->add_option("--fail", o.thresholds.fail, "per-channel error over which a pixel fails")->check(number(0, kHuge))->capture_default_str();
  cmd->add_option("--failpercent", o.thresholds.failpercent, "percent of pixels allowed to fail")->check(number(0, 100))->capture_default_str();
  cmd->add_option("--hardfail", o.thresholds.hardfail, "fail if any error exceeds this")->check(number(0, kHuge, true))->capture_default_str();
  cmd->add_option("--warn", o.thresholds.warn, "per-channel error over which a pixel warns")->check(number(0, kHuge))->capture_default_str();
  cmd->add_option("--warnpercent", o.thresholds.warnpercent, "percent of pixels allowed to warn")->check(number(0, 100))->capture_default_str();
  cmd->add_option("--hardwarn", o.thresholds.hardwarn, "warn if any error exceeds this (default: inf)")->check(number(0, kHuge, true));
  cmd->add_option("--channels", o.channels, "compare only these channels, e.g. R,G,B (default: all; both images must have the same set)")->delimiter(',');
  cmd->add_option("--alpha", o.alpha, "compare: alpha is a channel like the others; ignore: skip A; premultiply: compare color times alpha")
      ->check(CLI::IsMember({"compare", "ignore", "premultiply"}))->capture_default_str();
  cmd->add_option("--scale", o.scale, "multiply both images by this before comparing (float images with large values)")->check(number(1e-30, kHuge))->capture_default_str();
  cmd->add_option("--frames", o.frames, "frame range A-B, A-BxS (every S-th) or N for #### / %04d patterns; default: the frames found on disk");
  cmd->add_option("--out", o.out, "write a difference image (.exr or .png; a directory for sequences and directories)");
  cmd->add_option("--out-scale", o.out_scale, "scale of the absolute difference image (default: 1 / max error)")->check(number(1e-30, kHuge));
  cmd->add_option("--metric", o.metrics, "extra metric: flip (NVIDIA's FLIP, LDR or HDR)")->check(CLI::IsMember({"flip"}));
  cmd->add_option("--flip-fail", o.flip_fail, "fail when the mean FLIP error exceeds this")->check(number(0, 1))->capture_default_str();
  cmd->add_option("--flip-mode", o.flip_mode, "ldr, hdr, or auto (hdr for half/float images, ldr for 8/16-bit ones)")
      ->check(CLI::IsMember({"auto", "ldr", "hdr"}))->capture_default_str();
  cmd->add_option("--ppd", o.ppd, "FLIP viewing condition in pixels per degree (default: 0.7 m from a 0.7 m wide 3840-pixel display)")
      ->check(number(1e-3, 1e6))->capture_default_str();
  cmd->add_option("--tonemapper", o.tonemapper, "HDR-FLIP tone mapper: aces, hable, reinhard")->check(CLI::IsMember({"aces", "hable", "reinhard"}))->capture_default_str();
}

int runDiff(const GlobalOptions& global, DiffOptions& o) {
  o.flip = std::find(o.metrics.begin(), o.metrics.end(), "flip") != o.metrics.end();
  if (o.thresholds.hardfail < o.thresholds.fail) throw usageError(fmt::format("--hardfail {} is below --fail {}", o.thresholds.hardfail, o.thresholds.fail));
  Job job{o, {}, global.effectiveJobs()};
  job.compare.thresholds = o.thresholds;
  job.compare.channels = o.channels;
  job.compare.alpha = o.alpha == "ignore" ? diff::AlphaMode::kIgnore : o.alpha == "premultiply" ? diff::AlphaMode::kPremultiply : diff::AlphaMode::kCompare;
  job.compare.scale = o.scale;
  job.compare.jobs = global.effectiveJobs();

  std::error_code ec;
  const bool dirs = fs::is_directory(o.a, ec) && fs::is_directory(o.b, ec);
  auto pa = parseFramePattern(o.a), pb = parseFramePattern(o.b);
  std::string mode = dirs ? "directory" : (pa || pb) ? "sequence" : "pair";
  if (!o.frames.empty() && mode != "sequence") throw usageError("--frames needs frame patterns (#### or %04d) in A and B");

  // name, a, b for every comparison.
  std::vector<std::tuple<std::string, fs::path, fs::path>> work;
  if (mode == "pair") {
    work.emplace_back(fs::path(o.a).filename().string(), o.a, o.b);
  } else if (mode == "sequence") {
    if (!pa || !pb) throw usageError(fmt::format("{} has no frame pattern (#### or %04d) but {} has", pa ? o.b : o.a, pa ? o.a : o.b));
    std::set<long> frames;
    if (!o.frames.empty()) {
      for (long f : parseFrameRange(o.frames, "--frames")) frames.insert(f);
    } else {
      frames = framesOnDisk(*pa);
      std::set<long> fb = framesOnDisk(*pb);
      frames.insert(fb.begin(), fb.end());
      if (frames.empty()) throw runtimeError(fmt::format("no frames found for {} or {}", o.a, o.b));
    }
    for (long f : frames) work.emplace_back(fs::path(pa->name(f)).filename().string(), pa->name(f), pb->name(f));
  } else {
    std::set<std::string> names = imagesUnder(o.a), nb = imagesUnder(o.b);
    names.insert(nb.begin(), nb.end());
    if (names.empty()) throw runtimeError(fmt::format("no image files in {} or {}", o.a, o.b));
    for (const std::string& n : names) work.emplace_back(n, fs::path(o.a) / n, fs::path(o.b) / n);
  }
  if (mode == "pair") {
    for (const fs::path& p : {fs::path(o.a), fs::path(o.b)}) {
      if (!fs::exists(p, ec)) throw runtimeError(fmt::format("cannot read {}: no such file", p.string()));
    }
  }
  if (o.out && mode != "pair") fs::create_directories(*o.out, ec);

  std::vector<PairResult> results(work.size());
  if (mode != "pair") job.flip_jobs = job.compare.jobs = 1;  // frames run in parallel instead
  parallelFor(work.size(), mode == "pair" ? 1 : global.effectiveJobs(), [&](size_t i) {
    const auto& [name, a, b] = work[i];
    std::optional<fs::path> out;
    if (o.out) {
      if (mode == "pair") {
        out = *o.out;
      } else {
        fs::path rel(name);
        out = *o.out / rel.parent_path() / (rel.stem().string() + ".diff" + (o.flip ? ".png" : ".exr"));
        fs::create_directories(out->parent_path(), ec);
      }
    }
    results[i] = comparePair(job, name, a, b, out);
  });

  bool unreadable = false;
  size_t counts[3] = {0, 0, 0};
  diff::Verdict overall = diff::Verdict::kPass;
  for (const PairResult& r : results) {
    unreadable |= !r.error.empty();
    ++counts[static_cast<int>(r.verdict)];
    overall = std::max(overall, r.verdict);
  }
  if (mode == "pair" && unreadable) throw runtimeError(results[0].error);

  if (global.json) {
    nlohmann::json j = {{"mode", mode}, {"verdict", diff::verdictName(overall)},
                        {"thresholds", {{"fail", o.thresholds.fail}, {"failpercent", o.thresholds.failpercent},
                                        {"hardfail", o.thresholds.hardfail}, {"warn", o.thresholds.warn},
                                        {"warnpercent", o.thresholds.warnpercent},
                                        {"hardwarn", std::isfinite(o.thresholds.hardwarn) ? nlohmann::json(o.thresholds.hardwarn) : nlohmann::json("inf")}}},
                        {"results", nlohmann::json::array()}};
    if (o.flip) j["thresholds"]["flip_fail"] = o.flip_fail;
    for (const PairResult& r : results) j["results"].push_back(toJson(r));
    if (mode != "pair") j["summary"] = {{"total", results.size()}, {"pass", counts[0]}, {"warn", counts[1]}, {"fail", counts[2]}};
    std::fputs((j.dump(2) + "\n").c_str(), stdout);
  } else if (!global.quiet) {
    std::string text;
    if (mode == "pair") {
      text = detailText(results[0], o);
    } else {
      for (const PairResult& r : results) text += global.verbose ? detailText(r, o) : lineText(r);
      std::vector<std::string> missing_a, missing_b;
      for (const PairResult& r : results) {
        if (r.missing == "A") missing_a.push_back(r.name);
        if (r.missing == "B") missing_b.push_back(r.name);
      }
      text += fmt::format("{}: {} {} compared: {} PASS, {} WARN, {} FAIL{}{}\n", diff::verdictName(overall), results.size(),
                          mode == "sequence" ? "frames" : "files", counts[0], counts[1], counts[2],
                          missing_a.empty() ? "" : fmt::format("; missing in A: {}", fmt::join(missing_a, ", ")),
                          missing_b.empty() ? "" : fmt::format("; missing in B: {}", fmt::join(missing_b, ", ")));
    }
    std::fputs(text.c_str(), stdout);
  }
  if (unreadable) return static_cast<int>(ExitCode::kRuntime);
  return overall == diff::Verdict::kFail ? static_cast<int>(ExitCode::kDifference) : 0;
}

}  // namespace dusk::cli
