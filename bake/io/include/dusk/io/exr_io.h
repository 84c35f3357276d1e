// OpenEXR writing, reading and inspection (the OpenEXR library itself: OpenImageIO would cost every
// dusk start-up a quarter of a second of library loading, which the warm-cache path cannot afford).
//
// writeExr writes one scanline part with the given channels, pixel type and compression, plus dusk:*
// string/int/float attributes that record what produced it. Writing is deterministic: no
// timestamps, host names or software versions are added. The file is written atomically.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dusk/image.h"

namespace dusk::io {


struct ExrOptions {
  bool half = false;                // 16-bit half floats instead of 32-bit floats
  std::string compression = "zip";  // none, zip, zips, piz, pxr24, b44, dwaa, ...
  int zip_level = -1;               // zlib level 1..9 for zip/zips; -1: OpenEXR's default
};

// Writes image to path atomically (a temp file in the same directory, renamed when complete).
// A runtime Error naming the file on failure.
void writeExr(const std::filesystem::path& path, const Image& image, const ExrOptions& options = {});
// Writes image to exactly this path (used for temp paths handed out by the asset store).
void writeExrDirect(const std::filesystem::path& path, const Image& image, const ExrOptions& options = {});
// Reads the first part as float pixels with all its channels (R, G, B, A first, then the others in
// the file's order) and its dusk:* attributes
// (pixel_type "half" when every channel is half). ExrOptions::half decides how a write stores it.
Image readExr(const std::filesystem::path& path);

// A multi-part EXR: one part per image, each named and carrying its own dusk:* attributes; all
// parts share the first part's display window (a smaller part, e.g. a mip level, has a smaller
// data window at the origin). Volumes are stored this way, one part per z slice (OpenEXR has no volumes).
struct ExrPart {
  std::string name;
  Image image;
};
void writeExrPartsDirect(const std::filesystem::path& path, const std::vector<ExrPart>& parts, const ExrOptions& options = {});
// Every part, read like readExr reads the first.
std::vector<ExrPart> readExrParts(const std::filesystem::path& path);

struct ExrPartInfo {
  std::string name;
  int width = 0;
  int height = 0;
  int x = 0;  // data window origin
  int y = 0;
  std::vector<std::string> channels;  // "R half", "Y float", ...
  std::string compression;
  bool tiled = false;
  std::map<std::string, std::string> dusk_attributes;  // full name ("dusk:seed") -> value as text
};

// Every part of an EXR file; a runtime Error naming the file when it is not a readable EXR.
std::vector<ExrPartInfo> inspectExr(const std::filesystem::path& path);

}  // namespace dusk::io
