// Textures from dusk images.
#pragma once

#include <string>
#include <vector>

#include "dusk/gl/gl_api.h"
#include "dusk/gl/object.h"
#include "dusk/image.h"

namespace dusk::gl {

// RGBA float pixels of an image's channels `names` (missing ones: 0, alpha 1).
std::vector<float> rgbaOf(const Image& img, const std::vector<std::string>& names);

// A linear-filtered 2D texture of the image's `channels` in `format`; with `mipmaps`, a full mip
// chain and trilinear filtering.
Texture texture2D(const GlApi& gl, const Image& img, const std::vector<std::string>& channels, GLenum format, GLenum wrap_u, GLenum wrap_v,
                 bool mipmaps = false);

// A 2D array texture of same-sized layers (each layer's `channels`), mipmapped, repeating.
Texture textureArray(const GlApi& gl, const std::vector<const Image*>& layers, const std::vector<std::string>& channels, GLenum format);

}  // namespace dusk::gl
