#include "core/mesh/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                 std::vector<Eigen::Vector3f>& points, std::vector<Eigen::Vector3i>& faces) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(points.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      points.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                         base + static_cast<int>(face.mIndices[1]),
                         base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    append_node(scene, *node.mChildren[c], transform, points, faces);
}

}  // namespace

Mesh load_mesh(const std::filesystem::path& path, MeshCleanReport* report) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw file_error(name, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw file_error(name, "is a directory, not a mesh");
  if (!std::ifstream(path, std::ios::binary).good())
    throw file_error(name, "cannot be opened for reading");

  Assimp::Importer importer;
  // Triangulate polygons; keep everything else (welding and cleaning are ours, by position).
  const aiScene* scene = importer.ReadFile(name, aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown reason";
    throw file_error(name, "not a mesh assimp can read (unsupported or malformed format): " + why);
  }

  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3i> faces;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), points, faces);
  if (faces.empty()) throw file_error(name, "contains no triangles");

  RowMatrixX3f V(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = points[i];
  RowMatrixX3i F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) F.row(static_cast<Eigen::Index>(i)) = faces[i];
  return build_mesh(V, F, name, report);
}

}  // namespace suiboku
