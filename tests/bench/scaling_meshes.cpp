#include "tests/bench/scaling_meshes.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <filesystem>
#include <stdexcept>

#include "core/mesh/mesh_io.hpp"
#include "core/mesh/subdivision.hpp"

namespace suiboku::bench {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

}  // namespace

const std::vector<ScalingSize>& scaling_sizes() {
  static const std::vector<ScalingSize> sizes = {
      {"10k", 10'000, 0}, {"30k", 30'000, 0}, {"bunny", 0, 0},   {"100k", 25'000, 1},
      {"300k", 0, 1},     {"1M", 62'500, 2},  {"2M", 31'250, 3},
  };
  return sizes;
}

const ScalingSize& scaling_size(const std::string& name) {
  for (const ScalingSize& s : scaling_sizes())
    if (s.name == name) return s;
  throw std::invalid_argument("no scaling size " + name);
}

Mesh decimate_mesh(const Mesh& mesh, int faces) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> ids;
  ids.reserve(static_cast<std::size_t>(mesh.num_vertices()));
  for (int i = 0; i < mesh.num_vertices(); ++i)
    ids.push_back(sm.add_vertex({mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2)}));
  for (int f = 0; f < mesh.num_faces(); ++f)
    sm.add_face(ids[static_cast<std::size_t>(mesh.F(f, 0))],
                ids[static_cast<std::size_t>(mesh.F(f, 1))],
                ids[static_cast<std::size_t>(mesh.F(f, 2))]);  // a non-manifold face is skipped
  // About 3/2 edges per face on a (nearly) closed mesh.
  const CGAL::Surface_mesh_simplification::Count_stop_predicate<SurfaceMesh> stop(
      static_cast<std::size_t>(faces) * 3 / 2);
  CGAL::Surface_mesh_simplification::edge_collapse(sm, stop);
  sm.collect_garbage();
  RowMatrixX3f V(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  RowMatrixX3i F(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  for (const auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    V.row(static_cast<Eigen::Index>(v.idx())) << static_cast<float>(p.x()),
        static_cast<float>(p.y()), static_cast<float>(p.z());
  }
  Eigen::Index row = 0;
  for (const auto f : sm.faces()) {
    int k = 0;
    for (const auto v : sm.vertices_around_face(sm.halfedge(f)))
      F(row, k++) = static_cast<int>(v.idx());
    ++row;
  }
  return build_mesh(V, F, "decimated mesh");
}

Mesh make_scaling_mesh(const ScalingSize& size) {
  const Mesh bunny = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const Mesh base = size.base_faces > 0 ? decimate_mesh(bunny, size.base_faces) : bunny;
  return subdivide_loop(base, size.levels);
}

}  // namespace suiboku::bench
