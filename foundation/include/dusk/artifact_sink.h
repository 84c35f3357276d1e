// Where a producer (an asset generator) writes its files: file("drc") returns a path to write,
// a temp file that the owner (the asset store) renames into place once every file is complete.
#pragma once

#include <filesystem>
#include <string_view>

namespace dusk {

class ArtifactSink {
 public:
  virtual ~ArtifactSink() = default;
  virtual std::filesystem::path file(std::string_view extension) = 0;
};

}  // namespace dusk
