// libdusk_oiio.so: OpenImageIO behind the OiioPlugin table. See oiio_plugin.h.
#include "dusk/io/oiio_plugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <dlfcn.h>
#include <png.h>

#include <map>
#include <mutex>
#include <string_view>

namespace dusk::io {
namespace {

namespace OIIO = OIIO_NAMESPACE;

// libpng prints "libpng error: ..." on stderr when a struct has no error handler, or when its
// handler returns, as OpenImageIO 2.4's does (it records the message, which dusk reports). This
// module defines png_create_read_struct, png_create_write_struct and png_set_error_fn, which
// OpenImageIO (loaded as this module's dependency) binds to before libpng's own: they install
// forwardError, which calls the caller's handler, if any, then jumps back as libpng's default
// handler does, without printing; warnings without a handler are dropped.
std::mutex g_handlers_mutex;
std::map<png_structp, png_error_ptr> g_handlers;  // each struct's own error handler

void forwardError(png_structp png, png_const_charp message) {
  png_error_ptr handler = nullptr;
  {
    std::lock_guard<std::mutex> lock(g_handlers_mutex);
    if (auto it = g_handlers.find(png); it != g_handlers.end()) handler = it->second;
  }
  if (handler) handler(png, message);
  png_longjmp(png, 1);
}
void quietWarning(png_structp, png_const_charp) {}

void setHandler(png_structp png, png_error_ptr handler) {
  if (!png) return;
  std::lock_guard<std::mutex> lock(g_handlers_mutex);
  g_handlers[png] = handler;  // a struct at a freed one's address replaces the entry
}

using CreateStruct = png_structp (*)(png_const_charp, png_voidp, png_error_ptr, png_error_ptr);
using SetErrorFn = void (*)(png_structp, png_voidp, png_error_ptr, png_error_ptr);

template <typename F>
F libpng(const char* name) {
  auto f = reinterpret_cast<F>(::dlvsym(RTLD_NEXT, name, "PNG16_0"));
  return f ? f : reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

png_structp createQuietly(const char* name, png_const_charp version, png_voidp error_ptr, png_error_ptr error_fn,
                          png_error_ptr warn_fn) {
  auto real = libpng<CreateStruct>(name);
  if (!real) return nullptr;  // libpng is not loaded: OpenImageIO reports that it cannot read PNG
  png_structp png = real(version, error_ptr, forwardError, warn_fn ? warn_fn : quietWarning);
  setHandler(png, error_fn);
  return png;
}

// OpenImageIO's errors can span lines (the same failure from two layers): one line, duplicates dropped.
std::string oneLine(const std::string& text) {
  std::string out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    std::string_view line = std::string_view(text).substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!line.empty() && out.find(line) == std::string::npos) {
      if (!out.empty()) out += "; ";
      out += line;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string typeName(const OIIO::TypeDesc& t) {
  if (t == OIIO::TypeDesc::UINT8) return "uint8";
  if (t == OIIO::TypeDesc::UINT16) return "uint16";
  if (t == OIIO::TypeDesc::HALF) return "half";
  if (t == OIIO::TypeDesc::FLOAT) return "float";
  return t.c_str();
}

std::string readImage(const std::string& path, Image& out) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return oneLine(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth > 1) return "volume images are not supported";
  if (std::string why = imageSizeProblem(spec.width, spec.height, spec.nchannels); !why.empty()) return why;
  out.width = spec.width;
  out.height = spec.height;
  out.channels = spec.channelnames;
  out.pixel_type = typeName(spec.format);
  out.pixels.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.pixels.data())) return oneLine(in->geterror());
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    std::string name = p.name().string();
    if (name.rfind("dusk:", 0) != 0) continue;
    if (p.type() == OIIO::TypeDesc::INT) out.attributes[name.substr(5)] = p.get_int();
    else if (p.type() == OIIO::TypeDesc::FLOAT) out.attributes[name.substr(5)] = p.get_float();
    else out.attributes[name.substr(5)] = p.get_string();
  }
  return in->close() ? "" : oneLine(in->geterror());
}

std::string encodeImage(const std::string& path, const Image& image, int bits, int level, std::vector<unsigned char>& bytes) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return OIIO::geterror();
  if (!out->supports("ioproxy")) return "OpenImageIO cannot write this format to memory";
  OIIO::Filesystem::IOVecOutput memory(bytes);
  if (!out->set_ioproxy(&memory)) return out->geterror();
  OIIO::TypeDesc type = bits == 8 ? OIIO::TypeDesc::UINT8 : bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(image.width, image.height, static_cast<int>(image.channels.size()), type);
  spec.channelnames = image.channels;
  spec.alpha_channel = -1;
  for (size_t c = 0; c < image.channels.size(); ++c) {
    if (image.channels[c] == "A") spec.alpha_channel = static_cast<int>(c);
  }
  if (level >= 0) {
    spec.attribute("png:compressionLevel", level);
    spec.attribute("compression", "zip:" + std::to_string(level));  // TIFF
  }
  if (!out->open(path, spec)) return out->geterror();
  if (!out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data())) return out->geterror();
  return out->close() ? "" : out->geterror();
}

std::string inspectImage(const std::string& path, ImageFileInfo& out) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return oneLine(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  out.format = in->format_name();
  out.width = spec.width;
  out.height = spec.height;
  out.channels = spec.channelnames;
  out.pixel_type = typeName(spec.format);
  out.subimages = 1;
  while (in->seek_subimage(out.subimages, 0)) ++out.subimages;
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.name().string() == "ICCProfile" || p.name().string() == "Exif:MakerNote") {
      out.attributes[p.name().string()] = std::to_string(p.datasize()) + " bytes";
    } else {
      out.attributes[p.name().string()] = p.get_string();
    }
  }
  in->close();
  return "";
}

const OiioPlugin kPlugin = {kOiioPluginAbi, readImage, encodeImage, inspectImage};

}  // namespace
}  // namespace dusk::io

extern "C" const dusk::io::OiioPlugin* dusk_oiio_plugin() { return &dusk::io::kPlugin; }

extern "C" png_structp png_create_read_struct(png_const_charp version, png_voidp error_ptr, png_error_ptr error_fn,
                                              png_error_ptr warn_fn) {
  return dusk::io::createQuietly("png_create_read_struct", version, error_ptr, error_fn, warn_fn);
}

extern "C" png_structp png_create_write_struct(png_const_charp version, png_voidp error_ptr, png_error_ptr error_fn,
                                               png_error_ptr warn_fn) {
  return dusk::io::createQuietly("png_create_write_struct", version, error_ptr, error_fn, warn_fn);
}

extern "C" void png_set_error_fn(png_structp png, png_voidp error_ptr, png_error_ptr error_fn, png_error_ptr warn_fn) {
  static const auto real = dusk::io::libpng<dusk::io::SetErrorFn>("png_set_error_fn");
  if (!real) return;
  dusk::io::setHandler(png, error_fn);
  real(png, error_ptr, dusk::io::forwardError, warn_fn ? warn_fn : dusk::io::quietWarning);
}
