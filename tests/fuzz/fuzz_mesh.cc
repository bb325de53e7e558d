// glTF / GLB / OBJ bytes -> load_mesh_file, through a file on tmpfs.
//
// load_mesh_file takes a path and picks its reader by the extension (.gltf, .glb: tinygltf;
// anything else: assimp), so the bytes are written to a per-process file in /dev/shm named by
// what they look like: "glTF" magic -> in.glb, a JSON object -> in.gltf, anything else -> in.obj.
// (A memfd has no extension; /dev/shm is the same tmpfs without the need to name the fd.) Shipped
// files are seeds as they are. Expected: a mesh or vtr::InputError; anything else is a finding.
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/input_error.h"
#include "engine/mesh.h"
#include "tests/fuzz/fuzz_support.h"

namespace vtr::fuzz {
namespace {

std::string base64_decode(const std::string& text) {
  std::string out;
  unsigned value = 0;
  int bits = 0;
  for (const char c : text) {
    int d = -1;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    if (c >= '0' && c <= '9') d = c - '0' + 52;
    if (c == '+') d = 62;
    if (c == '/') d = 63;
    if (d < 0) continue;
    value = (value << 6) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((value >> bits) & 0xFF));
    }
  }
  return out;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// A .gltf whose one buffer is a data URI, as a GLB: the JSON chunk, then the buffer as BIN.
std::string gltf_to_glb(const std::string& gltf_text) {
  nlohmann::json gltf = nlohmann::json::parse(gltf_text);
  const std::string uri = gltf["buffers"][0]["uri"].get<std::string>();
  std::string bin = base64_decode(uri.substr(uri.find(',') + 1));
  gltf["buffers"][0].erase("uri");
  std::string json = gltf.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back('\0');
  std::string glb = "glTF";
  put_u32(glb, 2);
  put_u32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put_u32(glb, static_cast<std::uint32_t>(json.size()));
  glb += "JSON" + json;
  put_u32(glb, static_cast<std::uint32_t>(bin.size()));
  glb += std::string("BIN\0", 4) + bin;
  return glb;
}

}  // namespace

void write_seeds(const std::string& dir) {
  for (const std::string& folder :
       {source_dir() + "/models/assets", source_dir() + "/tests/data/meshes"}) {
    for (const std::string& path : files_in(folder, {".gltf", ".glb", ".obj"}))
      write_seed(dir, std::filesystem::path(path).filename().string(), read_file(path));
  }
  for (const char* name : {"tetrahedron", "tetrahedron_with_points"}) {
    const std::string gltf = read_file(source_dir() + "/tests/data/meshes/" + name + ".gltf");
    write_seed(dir, std::string(name) + ".glb", gltf_to_glb(gltf));
  }
  write_seed(
      dir, "quad_faces.obj",
      "o q\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1 4/1/1\n"
      "l 1 3\np 2\ng rest\nf -1 -2 -3\n");
}

}  // namespace vtr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const char* name = "in.obj";
  if (bytes.compare(0, 4, "glTF") == 0)
    name = "in.glb";
  else if (first != std::string::npos && bytes[first] == '{')
    name = "in.gltf";
  const std::string path = vtr::fuzz::scratch_dir() + "/" + name;
  vtr::fuzz::write_file(path, bytes);
  try {
    const vtr::TriangleMesh mesh = vtr::load_mesh_file(path, Eigen::Vector3d::Ones(), "mesh.file");
    for (const auto& t : mesh.triangles) {
      for (const std::uint32_t v : t) {
        if (v >= mesh.positions_m.size()) std::abort();  // the loaders promise valid indices
      }
    }
    (void)mesh.bounds_min();
    (void)mesh.bounds_max();
  } catch (const vtr::InputError&) {
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected("load_mesh_file", e);
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  return 0;
}
