// The interface of libdusk_oiio.so, the module through which dusk reads and writes every image
// format other than OpenEXR (PNG, TIFF, JPEG, ...) with OpenImageIO.
//
// Linking OpenImageIO pulls in some 260 shared libraries (OpenCV, FFmpeg, GDAL, ...) whose loading
// costs a quarter of a second at every start, so dusk loads the module with dlopen only when a
// non-EXR image is actually read or written (dusk/io/image_io.h). Both sides are built together
// by this project, so the table may use C++ types.
#pragma once

#include <string>
#include <vector>

#include "dusk/image.h"
#include "dusk/io/image_io.h"

namespace dusk::io {

inline constexpr int kOiioPluginAbi = 4;

struct OiioPlugin {
  int abi = kOiioPluginAbi;
  // Each returns an empty string on success, else the error message (without the file name).
  std::string (*read)(const std::string& path, Image& out);
  // bits: 8 or 16 (unsigned integers, values 0..1 clamped and rounded) or 32 (float, e.g. TIFF).
  // level: zlib level for formats that deflate (PNG, TIFF with zip), -1 for the default.
  // Encodes into bytes in memory (the format from path's extension; no file is opened): OIIO's
  // file writers do not report failed writes (a full disk gave a short PNG and no error), so the
  // caller writes the bytes with checked I/O.
  std::string (*encode)(const std::string& path, const Image& image, int bits, int level, std::vector<unsigned char>& bytes);
  // The header of the file (no pixels read).
  std::string (*inspect)(const std::string& path, ImageFileInfo& out);
};

}  // namespace dusk::io

extern "C" const dusk::io::OiioPlugin* dusk_oiio_plugin();
