#include "dusk/io/exr_io.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompressionAttribute.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <fmt/format.h>

#include <Imath/half.h>

#include <algorithm>
#include <array>
#include <thread>

#include "dusk/atomic_file.h"
#include "dusk/error.h"

namespace dusk::io {

namespace {

constexpr std::array<std::pair<const char*, Imf::Compression>, 10> kCompressions = {{
    {"none", Imf::NO_COMPRESSION},
    {"rle", Imf::RLE_COMPRESSION},
    {"zips", Imf::ZIPS_COMPRESSION},
    {"zip", Imf::ZIP_COMPRESSION},
    {"piz", Imf::PIZ_COMPRESSION},
    {"pxr24", Imf::PXR24_COMPRESSION},
    {"b44", Imf::B44_COMPRESSION},
    {"b44a", Imf::B44A_COMPRESSION},
    {"dwaa", Imf::DWAA_COMPRESSION},
    {"dwab", Imf::DWAB_COMPRESSION},
}};

Imf::Compression compressionFor(const std::string& name, const std::filesystem::path& path) {
  for (const auto& [n, c] : kCompressions) {
    if (name == n) return c;
  }
  throw runtimeError(fmt::format("cannot write {}: unknown EXR compression \"{}\"", path.string(), name));
}

std::string compressionName(Imf::Compression c) {
  for (const auto& [n, value] : kCompressions) {
    if (c == value) return n;
  }
  return fmt::format("unknown ({})", static_cast<int>(c));
}

const char* pixelTypeName(Imf::PixelType t) {
  switch (t) {
    case Imf::HALF:
      return "half";
    case Imf::FLOAT:
      return "float";
    case Imf::UINT:
      return "uint";
    default:
      return "unknown";
  }
}

std::string attributeText(const Imf::Attribute& a) {
  if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&a)) return s->value();
  if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&a)) return std::to_string(i->value());
  if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a)) return fmt::format("{}", f->value());
  if (auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a)) return fmt::format("{}", d->value());
  if (auto* v = dynamic_cast<const Imf::V2fAttribute*>(&a)) return fmt::format("({}, {})", v->value().x, v->value().y);
  if (auto* v = dynamic_cast<const Imf::V3fAttribute*>(&a)) {
    return fmt::format("({}, {}, {})", v->value().x, v->value().y, v->value().z);
  }
  return fmt::format("<{}>", a.typeName());
}

// OpenEXR (de)compresses chunks on its own thread pool; the bytes written do not depend on it.
void useExrThreads() {
  static const bool once = [] {
    Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    return true;
  }();
  (void)once;
}

void requireExr(const std::filesystem::path& path) {
  useExrThreads();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw runtimeError(fmt::format("cannot read {}: no such file", path.string()));
  if (!Imf::isOpenExrFile(path.c_str())) throw runtimeError(fmt::format("cannot read {}: not an OpenEXR file", path.string()));
}

}  // namespace

namespace {

// The header and frame buffer of one image; `halves` keeps the converted data alive.
void describe(const std::filesystem::path& path, const Image& image, const ExrOptions& options, Imf::Header& header,
              Imf::FrameBuffer& frame, std::vector<Imath::half>& halves, const Image* display = nullptr) {
  const size_t nch = image.channels.size();
  if (image.width <= 0 || image.height <= 0 || nch == 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * nch) {
    throw runtimeError(fmt::format("cannot write {}: inconsistent image ({}x{}, {} channels, {} values)",
                                   path.string(), image.width, image.height, nch, image.pixels.size()));
  }
  // Every part of a multi-part file shares the first part's display window (mip levels are smaller).
  const Imath::Box2i data_window(Imath::V2i(0, 0), Imath::V2i(image.width - 1, image.height - 1));
  const Imath::Box2i display_window =
      display ? Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(display->width - 1, display->height - 1)) : data_window;
  header = Imf::Header(display_window, data_window);
  header.compression() = compressionFor(options.compression, path);
  if (options.zip_level >= 0) header.zipCompressionLevel() = options.zip_level;
  // OpenEXR converts between pixel types only when reading, so half data is converted here. Finite
  // values beyond half's range (the sun's disc, 1e9 cd/m2) are held at its largest, 65504: a
  // conversion would make them infinite, which readers average and filter into NaN and inf.
  if (options.half) {
    halves.resize(image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      const float v = image.pixels[i];
      halves[i] = std::isfinite(v) ? std::clamp(v, -65504.0f, 65504.0f) : v;
    }
  }
  const Imf::PixelType type = options.half ? Imf::HALF : Imf::FLOAT;
  const size_t value_size = options.half ? sizeof(Imath::half) : sizeof(float);
  const char* base = options.half ? reinterpret_cast<const char*>(halves.data()) : reinterpret_cast<const char*>(image.pixels.data());
  const size_t xstride = value_size * nch;
  const size_t ystride = xstride * static_cast<size_t>(image.width);
  for (size_t c = 0; c < nch; ++c) {
    header.channels().insert(image.channels[c], Imf::Channel(type));
    frame.insert(image.channels[c], Imf::Slice(type, const_cast<char*>(base + c * value_size), xstride, ystride));
  }
  for (const auto& [name, m] : image.matrices) {
    header.insert(name, Imf::M44fAttribute(Imath::M44f(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], m[12],
                                                       m[13], m[14], m[15])));
  }
  for (const auto& [name, value] : image.attributes) {
    std::string full = "dusk:" + name;
    if (const int* i = std::get_if<int>(&value)) header.insert(full, Imf::IntAttribute(*i));
    if (const float* f = std::get_if<float>(&value)) header.insert(full, Imf::FloatAttribute(*f));
    if (const std::string* s = std::get_if<std::string>(&value)) header.insert(full, Imf::StringAttribute(*s));
    if (const glm::vec3* v = std::get_if<glm::vec3>(&value)) header.insert(full, Imf::V3fAttribute(Imath::V3f(v->x, v->y, v->z)));
  }
}

}  // namespace

void writeExrDirect(const std::filesystem::path& path, const Image& image, const ExrOptions& options) {
  useExrThreads();
  Imf::Header header;
  Imf::FrameBuffer frame;
  std::vector<Imath::half> halves;
  describe(path, image, options, header, frame, halves);
  try {
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(image.height);
  } catch (const std::exception& e) {
    throw runtimeError(nameTargetIn(fmt::format("cannot write {}: {}", path.string(), e.what()), path));
  }
}

void writeExrPartsDirect(const std::filesystem::path& path, const std::vector<ExrPart>& parts, const ExrOptions& options) {
  useExrThreads();
  if (parts.empty()) throw runtimeError(fmt::format("cannot write {}: no parts", path.string()));
  std::vector<Imf::Header> headers(parts.size());
  std::vector<Imf::FrameBuffer> frames(parts.size());
  std::vector<std::vector<Imath::half>> halves(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    describe(path, parts[i].image, options, headers[i], frames[i], halves[i], &parts[0].image);
    headers[i].setName(parts[i].name);
    headers[i].setType(Imf::SCANLINEIMAGE);
  }
  try {
    Imf::MultiPartOutputFile out(path.c_str(), headers.data(), static_cast<int>(headers.size()));
    for (size_t i = 0; i < parts.size(); ++i) {
      Imf::OutputPart part(out, static_cast<int>(i));
      part.setFrameBuffer(frames[i]);
      part.writePixels(parts[i].image.height);
    }
  } catch (const std::exception& e) {
    throw runtimeError(nameTargetIn(fmt::format("cannot write {}: {}", path.string(), e.what()), path));
  }
}

void writeExr(const std::filesystem::path& path, const Image& image, const ExrOptions& options) {
  AtomicFile file(path);
  writeExrDirect(file.tempPath(), image, options);
  file.commit();
}

namespace {

// Reads one part (InputFile or InputPart) as float pixels, R, G, B, A first, with dusk:* attributes.
template <typename Reader>
Image readPart(Reader& in, const Imf::Header& header) {
  const Imath::Box2i dw = header.dataWindow();
  Image image;
  image.width = dw.max.x - dw.min.x + 1;
  image.height = dw.max.y - dw.min.y + 1;
  bool all_half = true;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    image.channels.push_back(it.name());
    all_half = all_half && it.channel().type == Imf::HALF;
  }
  // EXR stores channels sorted by name; present them as R, G, B, A first, the rest after.
  auto rank = [](const std::string& c) {
    static const std::array<const char*, 4> kOrder = {"R", "G", "B", "A"};
    for (size_t i = 0; i < kOrder.size(); ++i) {
      if (c == kOrder[i]) return static_cast<int>(i);
    }
    return 4;
  };
  std::stable_sort(image.channels.begin(), image.channels.end(), [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  image.pixel_type = all_half ? "half" : "float";
  const size_t nch = image.channels.size();
  if (std::string why = imageSizeProblem(image.width, image.height, static_cast<long long>(nch)); !why.empty()) throw std::runtime_error(why);
  image.pixels.resize(static_cast<size_t>(image.width) * image.height * nch);
  Imf::FrameBuffer frame;
  for (size_t c = 0; c < nch; ++c) {
    frame.insert(image.channels[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, dw, sizeof(float) * nch,
                                                     sizeof(float) * nch * image.width));
  }
  in.setFrameBuffer(frame);
  in.readPixels(dw.min.y, dw.max.y);
  for (auto it = header.begin(); it != header.end(); ++it) {
    std::string name = it.name();
    const Imf::Attribute& a = it.attribute();
    // 4x4 float matrices (worldToCamera, worldToNDC, ...) under their own names.
    if (auto* m = dynamic_cast<const Imf::M44fAttribute*>(&a)) {
      std::array<float, 16>& out = image.matrices[name];
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) out[static_cast<size_t>(r * 4 + c)] = m->value()[r][c];
      }
      continue;
    }
    if (name.rfind("dusk:", 0) != 0) continue;
    name = name.substr(5);
    if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&a)) image.attributes[name] = i->value();
    else if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a)) image.attributes[name] = f->value();
    else if (auto* v = dynamic_cast<const Imf::V3fAttribute*>(&a)) image.attributes[name] = glm::vec3(v->value().x, v->value().y, v->value().z);
    else image.attributes[name] = attributeText(a);
  }
  return image;
}

}  // namespace

Image readExr(const std::filesystem::path& path) {
  requireExr(path);
  try {
    Imf::InputFile in(path.c_str());
    return readPart(in, in.header());
  } catch (const std::exception& e) {
    throw runtimeError(fmt::format("cannot read {}: {}", path.string(), e.what()));
  }
}

std::vector<ExrPart> readExrParts(const std::filesystem::path& path) {
  requireExr(path);
  try {
    Imf::MultiPartInputFile in(path.c_str());
    // The parts together within the one-image limit, checked before any pixel is allocated.
    long long total = 0;
    for (int i = 0; i < in.parts(); ++i) {
      const Imath::Box2i dw = in.header(i).dataWindow();
      long long channels = 0;
      for (auto c = in.header(i).channels().begin(); c != in.header(i).channels().end(); ++c) ++channels;
      const long long w = std::max(0LL, static_cast<long long>(dw.max.x) - dw.min.x + 1);
      const long long h = std::max(0LL, static_cast<long long>(dw.max.y) - dw.min.y + 1);
      total += w * h * std::max(1LL, channels);
      if (total > kMaxImageValues) {
        throw std::runtime_error(fmt::format("its {} parts hold more than dusk reads in one file ({} values)", in.parts(), kMaxImageValues));
      }
    }
    std::vector<ExrPart> parts;
    for (int i = 0; i < in.parts(); ++i) {
      const Imf::Header& h = in.header(i);
      Imf::InputPart part(in, i);
      parts.push_back({h.hasName() ? h.name() : std::string(), readPart(part, h)});
    }
    return parts;
  } catch (const std::exception& e) {
    throw runtimeError(fmt::format("cannot read {}: {}", path.string(), e.what()));
  }
}

std::vector<ExrPartInfo> inspectExr(const std::filesystem::path& path) {
  requireExr(path);
  try {
    Imf::MultiPartInputFile in(path.c_str());
    std::vector<ExrPartInfo> parts;
    for (int i = 0; i < in.parts(); ++i) {
      const Imf::Header& h = in.header(i);
      ExrPartInfo part;
      if (h.hasName()) part.name = h.name();
      const Imath::Box2i dw = h.dataWindow();
      part.width = dw.max.x - dw.min.x + 1;
      part.height = dw.max.y - dw.min.y + 1;
      part.x = dw.min.x;
      part.y = dw.min.y;
      for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
        part.channels.push_back(fmt::format("{} {}", it.name(), pixelTypeName(it.channel().type)));
      }
      part.compression = compressionName(h.compression());
      part.tiled = h.hasTileDescription();
      for (auto it = h.begin(); it != h.end(); ++it) {
        std::string name = it.name();
        if (name.rfind("dusk:", 0) == 0) part.dusk_attributes[name] = attributeText(it.attribute());
      }
      parts.push_back(std::move(part));
    }
    return parts;
  } catch (const std::exception& e) {
    throw runtimeError(fmt::format("cannot read {}: {}", path.string(), e.what()));
  }
}

}  // namespace dusk::io
