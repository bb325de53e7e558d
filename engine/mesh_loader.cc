#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/DefaultLogger.hpp>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "engine/gltf_materials.h"
#include "engine/gltf_uris.h"
#include "engine/input_error.h"
#include "engine/mesh.h"
#include "engine/shipped_files.h"

namespace vtr {
namespace {

[[noreturn]] void mesh_error(const std::string& path, const std::string& key_path,
                             const std::string& message) {
  SourceLocation loc;
  loc.file = path;
  throw InputError(loc, key_path, message);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Local transform of a glTF node: its matrix, or translation * rotation * scale.
Eigen::Matrix4d gltf_node_transform(const tinygltf::Node& node) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[static_cast<std::size_t>(c * 4 + r)];
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3) {
    t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {  // glTF order: x, y, z, w
    t.rotate(
        Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  }
  if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
  return t.matrix();
}

// Reads element `i` of an accessor as `count` doubles (float or normalised-free integer data).
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, int accessor_index, const std::string& path,
                 const std::string& key_path) {
    if (accessor_index < 0 || accessor_index >= static_cast<int>(model.accessors.size())) {
      mesh_error(path, key_path, "glTF accessor index out of range");
    }
    accessor_ = &model.accessors[static_cast<std::size_t>(accessor_index)];
    if (accessor_->bufferView < 0 ||
        accessor_->bufferView >= static_cast<int>(model.bufferViews.size())) {
      mesh_error(path, key_path,
                 "glTF accessor without a valid bufferView (sparse data unsupported)");
    }
    const tinygltf::BufferView& view =
        model.bufferViews[static_cast<std::size_t>(accessor_->bufferView)];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
      mesh_error(path, key_path, "glTF bufferView refers to a missing buffer");
    }
    const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
    component_size_ = static_cast<std::size_t>(
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor_->componentType)));
    components_ = static_cast<std::size_t>(
        tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor_->type)));
    const std::size_t element = component_size_ * components_;
    stride_ = view.byteStride ? view.byteStride : element;
    // The accessor's elements must lie inside its view and the view inside the buffer. Every
    // sum and product is checked before it is formed: counts and offsets come from the file.
    const std::size_t view_end = view.byteLength > buffer.data.size() ||
                                         view.byteOffset > buffer.data.size() - view.byteLength
                                     ? 0
                                     : view.byteOffset + view.byteLength;
    const bool inside =
        component_size_ != 0 && components_ != 0 && view_end != 0 &&
        accessor_->byteOffset <= view_end - view.byteOffset &&
        (accessor_->count == 0 ||
         (element <= view_end - view.byteOffset - accessor_->byteOffset &&
          accessor_->count - 1 <=
              (view_end - view.byteOffset - accessor_->byteOffset - element) / stride_));
    if (!inside) {
      mesh_error(path, key_path,
                 "glTF accessor " + std::to_string(accessor_index) + " (count " +
                     std::to_string(accessor_->count) + ") reads past the end of its bufferView");
    }
    data_ = buffer.data.data() + view.byteOffset + accessor_->byteOffset;
  }

  std::size_t count() const { return accessor_->count; }
  std::size_t components() const { return components_; }

  // Component c of element `element` as a normalised accessor means it: unsigned integers / their
  // maximum (TEXCOORD_n may be UNSIGNED_BYTE or UNSIGNED_SHORT normalised), floats as they are.
  double normalized_component(std::size_t element, std::size_t c) const {
    const double v = component(element, c);
    if (!accessor_->normalized) return v;
    switch (accessor_->componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return v / 255.0;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return v / 65535.0;
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        return std::max(v / 127.0, -1.0);
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        return std::max(v / 32767.0, -1.0);
      default:
        return v;
    }
  }

  double component(std::size_t element, std::size_t c) const {
    const unsigned char* p = data_ + element * stride_ + c * component_size_;
    switch (accessor_->componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        return static_cast<std::int8_t>(*p);
      default:
        return 0.0;
    }
  }

 private:
  const tinygltf::Accessor* accessor_ = nullptr;
  const unsigned char* data_ = nullptr;
  std::size_t component_size_ = 0;
  std::size_t components_ = 0;
  std::size_t stride_ = 0;
};

// Appends each non-empty line of `text` to `out`, prefixed.
void append_lines(const std::string& text, const std::string& prefix,
                  std::vector<std::string>& out) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) out.push_back(prefix + line);
    start = end + 1;
  }
}

// glTF (y up, z front) -> vtr body axes (z up, x forward): a proper rotation (cyclic permutation).
Eigen::Matrix4d gltf_to_vtr_axes() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 2) = 1.0;  // x_vtr = z_gltf
  m(1, 0) = 1.0;  // y_vtr = x_gltf
  m(2, 1) = 1.0;  // z_vtr = y_gltf
  m(3, 3) = 1.0;
  return m;
}

// Appends the texture coordinates of the primitive's `vertex_count` vertices, the last ones of
// out.positions_m, to out.uvs (zeros first for earlier untextured vertices): its TEXCOORD_<set>
// when its material has a base-colour texture and it has that set (returns true). Else leaves
// out.uvs (load_gltf pads it) and returns false, with a warning when the set is missing.
bool append_gltf_uvs(const tinygltf::Model& model, const tinygltf::Primitive& primitive, int set,
                     std::size_t vertex_count, TriangleMesh& out, const std::string& which,
                     const std::string& path, const std::string& key_path) {
  const auto texcoord = set < 0 ? primitive.attributes.end()
                                : primitive.attributes.find("TEXCOORD_" + std::to_string(set));
  if (texcoord == primitive.attributes.end()) {
    if (set >= 0) {
      out.load_warnings.push_back(which +
                                  "a primitive whose material has a base-colour texture "
                                  "lacks TEXCOORD_" +
                                  std::to_string(set) + ": it gets the base colour factor alone");
    }
    return false;
  }
  AccessorReader uvs(model, texcoord->second, path, key_path);
  if (uvs.components() != 2 || uvs.count() != vertex_count)
    mesh_error(path, key_path,
               which + "TEXCOORD_" + std::to_string(set) + " must be VEC2, one per POSITION");
  out.uvs.resize(out.positions_m.size() - vertex_count, Eigen::Vector2f::Zero());
  for (std::size_t i = 0; i < uvs.count(); ++i) {
    const Eigen::Vector2f uv(static_cast<float>(uvs.normalized_component(i, 0)),
                             static_cast<float>(uvs.normalized_component(i, 1)));
    if (!uv.allFinite())
      mesh_error(path, key_path,
                 which + "TEXCOORD_" + std::to_string(set) + " element " + std::to_string(i) +
                     " is not finite");
    out.uvs.push_back(uv);
  }
  return true;
}

void append_gltf_node(const tinygltf::Model& model, int node_index, const Eigen::Matrix4d& parent,
                      int depth, std::size_t& visits, GltfMaterials& materials, TriangleMesh& out,
                      const std::string& path, const std::string& key_path) {
  if (node_index < 0 || node_index >= static_cast<int>(model.nodes.size()) || depth > 64) {
    mesh_error(path, key_path, "glTF node hierarchy is invalid");
  }
  if (++visits > kMaxGltfNodeVisits) {
    mesh_error(path, key_path,
               "glTF scene expands to more than " + std::to_string(kMaxGltfNodeVisits) +
                   " node instances (nodes shared by many parents?)");
  }
  const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(node_index)];
  const Eigen::Matrix4d world = parent * gltf_node_transform(node);
  if (node.mesh >= 0) {
    if (node.mesh >= static_cast<int>(model.meshes.size()))
      mesh_error(path, key_path, "glTF node refers to a missing mesh");
    for (const tinygltf::Primitive& primitive :
         model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      const std::string which = "glTF mesh " + std::to_string(node.mesh) + ": ";
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES) {
        out.load_warnings.push_back(which + "a primitive of mode " +
                                    std::to_string(primitive.mode) +
                                    " (not TRIANGLES, 4) was skipped");
        continue;
      }
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) {
        out.load_warnings.push_back(which + "a primitive without POSITION was skipped");
        continue;
      }
      AccessorReader positions(model, position->second, path, key_path);
      if (positions.components() != 3) mesh_error(path, key_path, "glTF POSITION must be VEC3");
      if (positions.count() > kMaxMeshVertices - out.positions_m.size())
        mesh_error(path, key_path,
                   "mesh holds more than " + std::to_string(kMaxMeshVertices) + " vertices");
      const auto base = static_cast<std::uint32_t>(out.positions_m.size());
      for (std::size_t i = 0; i < positions.count(); ++i) {
        const Eigen::Vector4d p(positions.component(i, 0), positions.component(i, 1),
                                positions.component(i, 2), 1.0);
        out.positions_m.push_back((world * p).head<3>().cast<float>());
      }
      std::vector<std::uint32_t> indices;
      if (primitive.indices >= 0) {
        AccessorReader index_reader(model, primitive.indices, path, key_path);
        if (index_reader.count() / 3 > kMaxMeshVertices - out.triangles.size())
          mesh_error(path, key_path,
                     "mesh holds more than " + std::to_string(kMaxMeshVertices) + " triangles");
        for (std::size_t i = 0; i < index_reader.count(); ++i) {
          indices.push_back(static_cast<std::uint32_t>(index_reader.component(i, 0)));
        }
      } else {
        for (std::size_t i = 0; i < positions.count(); ++i)
          indices.push_back(static_cast<std::uint32_t>(i));
      }
      if (indices.size() % 3 != 0)
        mesh_error(path, key_path, "glTF triangle index count is not a multiple of 3");
      for (std::size_t i = 0; i < indices.size(); i += 3) {
        for (std::size_t k = 0; k < 3; ++k) {
          if (indices[i + k] >= positions.count())
            mesh_error(path, key_path, "glTF index out of range");
        }
        out.triangles.push_back({base + indices[i], base + indices[i + 1], base + indices[i + 2]});
      }
      int gltf_material = primitive.material;
      if (gltf_material >= static_cast<int>(model.materials.size())) {
        out.load_warnings.push_back(which + "a primitive refers to material " +
                                    std::to_string(gltf_material) +
                                    ", which does not exist: it gets the default material");
        gltf_material = -1;
      }
      const bool textured = append_gltf_uvs(model, primitive, materials.texcoord_set(gltf_material),
                                            positions.count(), out, which, path, key_path);
      const std::size_t first =
          out.parts.empty() ? 0 : out.parts.back().first_triangle + out.parts.back().triangle_count;
      const std::size_t material = materials.material(gltf_material, textured, out);
      if (!out.parts.empty() && out.parts.back().material == material) {
        out.parts.back().triangle_count = out.triangles.size() - out.parts.back().first_triangle;
      } else if (out.triangles.size() > first) {
        out.parts.push_back({first, out.triangles.size() - first, material});
      }
    }
  }
  for (int child : node.children)
    append_gltf_node(model, child, world, depth + 1, visits, materials, out, path, key_path);
}

// tinygltf's file access for the buffers and images a glTF names: shipped files from the
// binary, others from disk, and only inside the glTF's own folder (`user` points at it: "" for
// a glTF named by a bare file name). tinygltf tries BASE/URI, then ./URI: the second, a file of
// the working directory, is refused (check_gltf_uris has refused URIs that climb out already).
bool inside_gltf_folder(const std::string& path, const void* user) {
  const std::string& base = *static_cast<const std::string*>(user);
  if (base.empty()) return !path.empty() && path.front() != '/' && path.rfind("./", 0) != 0;
  const std::string prefix = base.back() == '/' ? base : base + "/";
  return path.compare(0, prefix.size(), prefix) == 0;
}

bool gltf_file_exists(const std::string& path, void* user) {
  if (!inside_gltf_folder(path, user)) return false;
  if (is_shipped_path(path)) return find_shipped_file(path) != nullptr;
  return tinygltf::FileExists(path, nullptr);
}

bool gltf_read_file(std::vector<unsigned char>* out, std::string* error, const std::string& path,
                    void* user) {
  if (!inside_gltf_folder(path, user)) {
    if (error != nullptr) *error = "outside the glTF's folder";
    return false;
  }
  if (!is_shipped_path(path)) return tinygltf::ReadWholeFile(out, error, path, nullptr);
  const ShippedFile* file = find_shipped_file(path);
  if (file == nullptr) {
    if (error != nullptr) *error = "no shipped file " + path;
    return false;
  }
  out->assign(file->data, file->data + file->size);
  return true;
}

TriangleMesh load_gltf(const std::string& bytes, const std::string& path,
                       const std::string& key_path) {
  check_gltf_uris(bytes, path, key_path);
  tinygltf::TinyGLTF loader;
  // tinygltf's own ExpandFilePath runs wordexp() on every URI; vtr's paths are taken as written,
  // and nothing is ever written.
  tinygltf::FsCallbacks files{};
  files.FileExists = &gltf_file_exists;
  files.ExpandFilePath = [](const std::string& file, void*) { return file; };
  files.ReadWholeFile = &gltf_read_file;
  files.WriteWholeFile = [](std::string* error, const std::string&,
                            const std::vector<unsigned char>&, void*) {
    if (error != nullptr) *error = "vtr never writes glTF files";
    return false;
  };
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  files.user_data = &base_dir;
  loader.SetFsCallbacks(files);
  tinygltf::Model model;
  loader.SetImageLoader(&keep_encoded_gltf_image, &model);
  std::string error, warning;
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    mesh_error(path, key_path, "glTF file larger than 4 GiB");
  const bool ok =
      lower_extension(path) == ".glb"
          ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                        reinterpret_cast<const unsigned char*>(bytes.data()),
                                        static_cast<unsigned int>(bytes.size()), base_dir)
          : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                       static_cast<unsigned int>(bytes.size()), base_dir);
  if (!ok) {
    std::string why = error.empty() ? warning : error;
    // tinygltf passes on nlohmann's exception text: keep its message, not its "[json.exception.
    // parse_error.101] " tag.
    if (why.rfind("[json.exception.", 0) == 0 && why.find("] ") != std::string::npos)
      why = "the JSON is malformed: " + why.substr(why.find("] ") + 2);
    mesh_error(path, key_path, "cannot read glTF: " + why);
  }
  TriangleMesh mesh;
  append_lines(warning, "glTF: ", mesh.load_warnings);
  const Eigen::Matrix4d root = gltf_to_vtr_axes();
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (scene >= static_cast<int>(model.scenes.size()))
      mesh_error(path, key_path, "glTF default scene missing");
    roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
  } else {
    for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i) roots.push_back(i);
  }
  std::size_t visits = 0;
  GltfMaterials materials(model, path, key_path);
  for (int node : roots)
    append_gltf_node(model, node, root, 0, visits, materials, mesh, path, key_path);
  if (mesh.textures.empty()) {  // no base-colour texture: a plain mesh, as before textures
    mesh.uvs.clear();
    mesh.materials.clear();
    mesh.parts.clear();
  } else {
    mesh.uvs.resize(mesh.positions_m.size(), Eigen::Vector2f::Zero());
  }
  return mesh;
}

// Collects assimp's warnings and errors while one file is read (assimp logs through a global
// logger; vtr reads meshes on one thread).
class AssimpWarnings : public Assimp::LogStream {
 public:
  explicit AssimpWarnings(std::vector<std::string>& out) : out_(out) {}
  void write(const char* message) override { append_lines(message, "assimp: ", out_); }

 private:
  std::vector<std::string>& out_;
};

// Installs an AssimpWarnings logger for its lifetime.
class ScopedAssimpLog {
 public:
  explicit ScopedAssimpLog(std::vector<std::string>& out) {
    Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
    Assimp::DefaultLogger::get()->attachStream(new AssimpWarnings(out),
                                               Assimp::Logger::Warn | Assimp::Logger::Err);
  }
  ~ScopedAssimpLog() { Assimp::DefaultLogger::kill(); }
  ScopedAssimpLog(const ScopedAssimpLog&) = delete;
  ScopedAssimpLog& operator=(const ScopedAssimpLog&) = delete;
};

// assimp's file system for a mesh read from memory: it has no other file (an OBJ's mtllib, a
// texture), where the default would open it in the working directory.
class NoFiles final : public Assimp::IOSystem {
 public:
  bool Exists(const char*) const override { return false; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char*, const char*) override { return nullptr; }
  void Close(Assimp::IOStream* stream) override { delete stream; }
};

// Reads the file at `path` through assimp, or `shipped`'s bytes (from memory, the extension as
// the format hint) when it is given.
TriangleMesh load_with_assimp(const std::string& path, const ShippedFile* shipped,
                              const std::string& key_path) {
  TriangleMesh mesh;
  const ScopedAssimpLog log(mesh.load_warnings);
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType;
  const std::string ext = lower_extension(path);
  const std::string hint = ext.empty() ? "" : ext.substr(1);   // "obj"
  if (shipped != nullptr) importer.SetIOHandler(new NoFiles);  // nothing beside it from disk
  const aiScene* scene = shipped != nullptr ? importer.ReadFileFromMemory(
                                                  shipped->data, shipped->size, flags, hint.c_str())
                                            : importer.ReadFile(path, flags);
  if (scene == nullptr)
    mesh_error(path, key_path, std::string("cannot read mesh: ") + importer.GetErrorString());
  std::size_t skipped_faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    if (part->mNumVertices > kMaxMeshVertices - mesh.positions_m.size() ||
        part->mNumFaces > kMaxMeshVertices - mesh.triangles.size())
      mesh_error(
          path, key_path,
          "mesh holds more than " + std::to_string(kMaxMeshVertices) + " vertices or triangles");
    const auto base = static_cast<std::uint32_t>(mesh.positions_m.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.positions_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) {
        ++skipped_faces;
        continue;
      }
      mesh.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (skipped_faces > 0) {
    mesh.load_warnings.push_back(std::to_string(skipped_faces) +
                                 " faces that are not triangles were skipped");
  }
  return mesh;
}

}  // namespace

TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const std::string& key_path) {
  const std::string ext = lower_extension(path);
  const bool gltf = ext == ".gltf" || ext == ".glb";
  const ShippedFile* shipped = nullptr;
  std::string bytes;  // glTF only; assimp reads the file itself (an OBJ's .mtl beside it)
  if (is_shipped_path(path)) {
    shipped = find_shipped_file(path);
    if (shipped == nullptr) mesh_error(path, key_path, "no shipped file has this name");
    if (gltf) bytes.assign(shipped->bytes());
  } else {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) mesh_error(path, key_path, "mesh file not found");
    if (!std::filesystem::is_regular_file(path, ec))
      mesh_error(path, key_path, "mesh path is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in.good()) mesh_error(path, key_path, "mesh file is not readable");
    if (gltf) bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  TriangleMesh mesh =
      gltf ? load_gltf(bytes, path, key_path) : load_with_assimp(path, shipped, key_path);
  if (mesh.triangles.empty()) mesh_error(path, key_path, "mesh holds no triangles");
  for (std::size_t v = 0; v < mesh.positions_m.size(); ++v) {
    const Eigen::Vector3f& p = mesh.positions_m[v];
    if (!p.allFinite()) {
      mesh_error(path, key_path,
                 "vertex " + std::to_string(v) + " is not finite (" + std::to_string(p.x()) + ", " +
                     std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")");
    }
  }
  const Eigen::Vector3f s = scale.cast<float>();
  for (auto& p : mesh.positions_m) p = p.cwiseProduct(s);
  return mesh;
}

}  // namespace vtr
