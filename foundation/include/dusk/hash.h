// Content hashing: XXH3-128 (xxhash) of bytes and files, as 32 lowercase hex digits.
//
// Used for asset keys (hash of a canonical recipe) and for the content hash recorded in a cache
// manifest. The hex form is big-endian (high 64 bits first), the same as `xxh128sum`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace dusk {

struct Hash128 {
  uint64_t high = 0;
  uint64_t low = 0;
  std::string hex() const;
  bool operator==(const Hash128&) const = default;
};

Hash128 hashBytes(std::string_view bytes);
// Streams the file; throws a runtime Error naming the file when it cannot be read.
Hash128 hashFile(const std::filesystem::path& path);

}  // namespace dusk
