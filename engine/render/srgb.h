// The sRGB transfer function (IEC 61966-2-1) that turns 8-bit sRGB-encoded texels into linear
// values; shared by the mesh loader (engine/mesh_texture.h) and the GL texture upload.
#pragma once

#include <cmath>
#include <cstdint>

namespace vtr {

/// Linear value 0..1 of an 8-bit sRGB-encoded value (IEC 61966-2-1: c/12.92 up to 0.04045, else
/// ((c + 0.055) / 1.055)^2.4, c = value / 255).
inline float srgb_to_linear(std::uint8_t value) {
  const double c = value / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

}  // namespace vtr
