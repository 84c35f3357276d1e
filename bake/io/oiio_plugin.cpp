// libdusk_oiio.so: OpenImageIO behind the OiioPlugin table. See oiio_plugin.h.
#include "dusk/io/oiio_plugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace dusk::io {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::string typeName(const OIIO::TypeDesc& t) {
  if (t == OIIO::TypeDesc::UINT8) return "uint8";
  if (t == OIIO::TypeDesc::UINT16) return "uint16";
  if (t == OIIO::TypeDesc::HALF) return "half";
  if (t == OIIO::TypeDesc::FLOAT) return "float";
  return t.c_str();
}

std::string readImage(const std::string& path, Image& out) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth > 1) return "volume images are not supported";
  if (std::string why = imageSizeProblem(spec.width, spec.height, spec.nchannels); !why.empty()) return why;
  out.width = spec.width;
  out.height = spec.height;
  out.channels = spec.channelnames;
  out.pixel_type = typeName(spec.format);
  out.pixels.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.pixels.data())) return in->geterror();
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    std::string name = p.name().string();
    if (name.rfind("dusk:", 0) != 0) continue;
    if (p.type() == OIIO::TypeDesc::INT) out.attributes[name.substr(5)] = p.get_int();
    else if (p.type() == OIIO::TypeDesc::FLOAT) out.attributes[name.substr(5)] = p.get_float();
    else out.attributes[name.substr(5)] = p.get_string();
  }
  return in->close() ? "" : in->geterror();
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

const OiioPlugin kPlugin = {kOiioPluginAbi, readImage, encodeImage};

}  // namespace
}  // namespace dusk::io

extern "C" const dusk::io::OiioPlugin* dusk_oiio_plugin() { return &dusk::io::kPlugin; }
