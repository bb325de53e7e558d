// Base-colour textures of meshes: decoding (stb_image, bounded before the decode) and their
// texels as linear values (glTF 2.0: base-colour textures are sRGB; engine/render/srgb.h).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/mesh.h"
#include "engine/render/srgb.h"  // srgb_to_linear

namespace vtr {

/// Linear RGB 0..1 of texel (col, row) of `texture` (row 0 at v = 0). Precondition: inside it.
Eigen::Vector3f texel_linear_rgb(const MeshTexture& texture, int col, int row);

/// Decodes the image file bytes (PNG, JPEG, BMP, TGA, ... as stb_image reads them; 16-bit
/// channels are rounded to 8, grey is spread to RGB, alpha is dropped) into texture.width,
/// height and srgb_rgb; the sampler fields are left as they are. The size is read from the
/// header first: an image wider or taller than kMaxTextureSide, or of more than texel_budget
/// texels, is refused before it is decoded. Throws InputError (file `path`, key `key_path`)
/// naming texture.name and why, for those and for bytes that are empty or do not decode.
void decode_mesh_texture(const unsigned char* bytes, std::size_t size, std::size_t texel_budget,
                         MeshTexture& texture, const std::string& path,
                         const std::string& key_path);

}  // namespace vtr
