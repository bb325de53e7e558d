// Test helper: small glTF files with base-colour textures, written by the tests that load and
// render them (tests/engine/gltf_materials_test.cc, tests/engine/render/gl_texture_test.cc).
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensors/png_encoder.h"

namespace vtr::test {

/// An image of a test glTF: encoded file bytes and where the glTF keeps them.
struct TestImage {
  enum class Where { kBufferView, kDataUri, kFile };
  std::string bytes;  ///< PNG (or deliberately broken) file bytes
  Where where = Where::kBufferView;
  std::string file_name;  ///< kFile: the URI, written beside the glTF
};

/// A material of a test glTF.
struct TestMaterial {
  int texture = -1;                                ///< index into TestGltf::textures; -1 none
  std::vector<double> factor{1.0, 1.0, 1.0, 1.0};  ///< baseColorFactor
};

/// A quad of a test glTF: four corners (glTF axes, metres) and their TEXCOORD_0, one material.
struct TestQuad {
  std::vector<float> positions;  ///< 4 x (x, y, z)
  std::vector<float> uvs;        ///< 4 x (u, v); empty: no TEXCOORD_0
  int material = -1;             ///< -1: no material
};

/// A glTF of quads (one primitive each), materials, textures (image i, optional sampler).
struct TestGltf {
  std::vector<TestQuad> quads;
  std::vector<TestMaterial> materials;
  std::vector<TestImage> images;
  std::vector<int> texture_images;  ///< texture t reads image texture_images[t]
  nlohmann::json samplers = nlohmann::json::array();
  std::vector<int> texture_samplers;  ///< per texture; -1 or missing: none
};

/// RGB PNG bytes of `width` x `height` texels, sRGB bytes row-major from the top row.
inline std::string rgb_png(const std::vector<unsigned char>& srgb, int width, int height) {
  return png_bytes(srgb, width, height, 3);
}

/// Standard base64 of `bytes`.
inline std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out.push_back(k[(v >> s) & 63]);
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out.push_back(k[(v >> 18) & 63]);
    out.push_back(k[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

/// Writes `gltf` as DIR/NAME (and its kFile images beside it); returns the glTF's path.
inline std::string write_test_gltf(const TestGltf& gltf, const std::string& dir,
                                   const std::string& name) {
  std::string bin;
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();
  const auto add_view = [&](const void* data, std::size_t size) {
    while (bin.size() % 4 != 0) bin.push_back('\0');
    views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}});
    bin.append(static_cast<const char*>(data), size);
    return views.size() - 1;
  };
  const auto add_accessor = [&](const void* data, std::size_t size, int component, int count,
                                const char* type) {
    accessors.push_back({{"bufferView", add_view(data, size)},
                         {"componentType", component},
                         {"count", count},
                         {"type", type}});
    return accessors.size() - 1;
  };
  nlohmann::json primitives = nlohmann::json::array();
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  for (const TestQuad& q : gltf.quads) {
    nlohmann::json p;
    p["attributes"]["POSITION"] = add_accessor(q.positions.data(), 48, 5126, 4, "VEC3");
    accessors.back()["min"] = {-100, -100, -100};
    accessors.back()["max"] = {100, 100, 100};
    if (!q.uvs.empty())
      p["attributes"]["TEXCOORD_0"] = add_accessor(q.uvs.data(), 32, 5126, 4, "VEC2");
    p["indices"] = add_accessor(indices, sizeof(indices), 5123, 6, "SCALAR");
    if (q.material >= 0) p["material"] = q.material;
    primitives.push_back(p);
  }
  nlohmann::json images = nlohmann::json::array();
  for (const TestImage& image : gltf.images) {
    switch (image.where) {
      case TestImage::Where::kBufferView:
        images.push_back({{"bufferView", add_view(image.bytes.data(), image.bytes.size())},
                          {"mimeType", "image/png"}});
        break;
      case TestImage::Where::kDataUri:
        images.push_back({{"uri", "data:image/png;base64," + base64(image.bytes)}});
        break;
      case TestImage::Where::kFile:
        if (image.file_name.find("..") == std::string::npos)  // never outside `dir`
          std::ofstream(dir + "/" + image.file_name, std::ios::binary) << image.bytes;
        images.push_back({{"uri", image.file_name}});
        break;
    }
  }
  nlohmann::json materials = nlohmann::json::array();
  for (const TestMaterial& m : gltf.materials) {
    nlohmann::json pbr = {{"baseColorFactor", m.factor}};
    if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
    materials.push_back({{"pbrMetallicRoughness", pbr}});
  }
  nlohmann::json textures = nlohmann::json::array();
  for (std::size_t t = 0; t < gltf.texture_images.size(); ++t) {
    nlohmann::json texture = {{"source", gltf.texture_images[t]}};
    if (t < gltf.texture_samplers.size() && gltf.texture_samplers[t] >= 0)
      texture["sampler"] = gltf.texture_samplers[t];
    textures.push_back(texture);
  }
  nlohmann::json j = {{"asset", {{"version", "2.0"}}},
                      {"scene", 0},
                      {"scenes", {{{"nodes", {0}}}}},
                      {"nodes", {{{"mesh", 0}}}},
                      {"meshes", {{{"primitives", primitives}}}},
                      {"accessors", accessors},
                      {"bufferViews", views},
                      {"buffers",
                       {{{"byteLength", bin.size()},
                         {"uri", "data:application/octet-stream;base64," + base64(bin)}}}}};
  if (!images.empty()) j["images"] = images;
  if (!materials.empty()) j["materials"] = materials;
  if (!textures.empty()) j["textures"] = textures;
  if (!gltf.samplers.empty()) j["samplers"] = gltf.samplers;
  const std::string path = dir + "/" + name;
  std::ofstream(path) << j.dump(1);
  return path;
}

}  // namespace vtr::test
