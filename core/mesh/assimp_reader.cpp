#include "core/mesh/assimp_reader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

struct RawMesh {
  std::vector<float> points;        // x y z per vertex
  std::vector<std::int32_t> faces;  // three vertex ids per triangle
};

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                 RawMesh& raw) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const auto base = static_cast<std::int64_t>(raw.points.size() / 3);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      raw.points.insert(raw.points.end(), {p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (int k = 0; k < 3; ++k)
        raw.faces.push_back(static_cast<std::int32_t>(base + face.mIndices[k]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    append_node(scene, *node.mChildren[c], transform, raw);
}

template <typename T>
void append_bytes(std::string& out, const T* data, std::size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

}  // namespace

std::string read_mesh_with_assimp(const std::string& name) {
  Assimp::Importer importer;
  // Validation first (ids in range, counts consistent), then triangulation; welding and
  // cleaning are ours, by position.
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_ValidateDataStructure | aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown reason";
    throw file_error(name, "not a mesh assimp can read (unsupported or malformed format): " + why);
  }
  RawMesh raw;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), raw);
  const std::uint64_t counts[2] = {raw.points.size() / 3, raw.faces.size() / 3};
  std::string out;
  append_bytes(out, counts, 2);
  append_bytes(out, raw.points.data(), raw.points.size());
  append_bytes(out, raw.faces.data(), raw.faces.size());
  return out;
}

void decode_mesh_reply(const std::string& bytes, const std::string& name, RowMatrixX3f& V,
                       RowMatrixX3i& F) {
  std::uint64_t counts[2] = {0, 0};
  if (bytes.size() < sizeof counts) throw file_error(name, "the mesh reader answered short");
  std::memcpy(counts, bytes.data(), sizeof counts);
  const std::uint64_t expected = sizeof counts + counts[0] * 12 + counts[1] * 12;
  if (counts[0] > (1u << 31) || counts[1] > (1u << 31) || bytes.size() != expected)
    throw file_error(name, "the mesh reader answered with inconsistent counts");
  V.resize(static_cast<Eigen::Index>(counts[0]), 3);
  F.resize(static_cast<Eigen::Index>(counts[1]), 3);
  std::memcpy(V.data(), bytes.data() + sizeof counts, counts[0] * 12);
  std::memcpy(F.data(), bytes.data() + sizeof counts + counts[0] * 12, counts[1] * 12);
}

}  // namespace suiboku
