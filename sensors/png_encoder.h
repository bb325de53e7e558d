// PNG encoding of the recorder's 8-bit images through libpng, tuned for speed: recorded frames
// are previews written while the simulation runs, so they use zlib's fastest level and no row
// filter instead of searching for the smallest file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vtr {

/// PNG file bytes of an 8-bit image, row-major, `channels` bytes per pixel (1 grey, 3 RGB,
/// 4 RGBA); pixels.size() must be width * height * channels. Throws std::runtime_error when
/// libpng fails (out of memory) or the sizes do not match.
std::string png_bytes(const std::vector<unsigned char>& pixels, int width, int height,
                      int channels = 3);

/// PNG file bytes of a 16-bit grey image (IR counts, BOP depth), row-major, width * height
/// samples. Throws std::runtime_error when libpng fails or the sizes do not match.
std::string png16_gray_bytes(const std::vector<std::uint16_t>& pixels, int width, int height);

}  // namespace vtr
