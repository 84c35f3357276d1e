// Reading and writing images of any format: OpenEXR through the OpenEXR library, everything else
// (PNG, TIFF, JPEG, HDR, ...) through OpenImageIO in the lazily loaded libdusk_oiio.so module
// (see oiio_plugin.h). Writes are atomic.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dusk/image.h"

namespace dusk::io {

// True when the file starts with the OpenEXR magic number.
bool isExrFile(const std::filesystem::path& path);

// Reads the whole first image; a runtime Error naming the file when it is missing or unreadable.
Image readImage(const std::filesystem::path& path);

// What a non-EXR image file's header says (through OpenImageIO; no pixels are read).
struct ImageFileInfo {
  std::string format;  // OpenImageIO's format name: "png", "tiff", "jpeg", ...
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;
  std::string pixel_type;  // "uint8", "uint16", "half", "float", ...
  int subimages = 1;
  std::map<std::string, std::string> attributes;  // the header's metadata, as text
};
// A runtime Error naming the file when OpenImageIO cannot open it.
ImageFileInfo inspectImage(const std::filesystem::path& path);

struct ImageWriteOptions {
  int bits = 16;                    // EXR: 16 (half) or 32 (float); others: 8, 16 or 32 where the format allows
  std::string compression = "zip";  // EXR only
  int level = -1;                   // zlib level 1..9 (EXR zip, PNG); -1: the library's default
};

// Writes by the extension of path (.exr, .png, .tif, .jpg, ...), atomically.
void writeImage(const std::filesystem::path& path, const Image& image, const ImageWriteOptions& options = {});

}  // namespace dusk::io
