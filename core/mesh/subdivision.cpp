#include "core/mesh/subdivision.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace suiboku {
namespace {

using Vec3 = Eigen::Vector3f;

// The corner of face f opposite edge e.
int opposite_corner(const Mesh& m, int f, int e) {
  for (int k = 0; k < 3; ++k)
    if (m.FE(f, k) == e) return m.F(f, (k + 2) % 3);
  return -1;
}

// Loop's edge points, one per edge, in edge order.
void edge_points(const Mesh& m, RowMatrixX3f& out, int first_row) {
  for (int e = 0; e < m.num_edges(); ++e) {
    const Vec3 a = m.V.row(m.E(e, 0)), b = m.V.row(m.E(e, 1));
    const int f0 = m.EF(e, 0), f1 = m.EF(e, 1);
    const int c = f0 >= 0 ? opposite_corner(m, f0, e) : -1;
    const int d = f1 >= 0 ? opposite_corner(m, f1, e) : -1;
    Vec3 p = 0.5f * (a + b);
    if (c >= 0 && d >= 0) p = 0.375f * (a + b) + 0.125f * (Vec3(m.V.row(c)) + Vec3(m.V.row(d)));
    out.row(first_row + e) = p;
  }
}

// Loop's vertex points: neighbour sums over all edges and over boundary edges.
void vertex_points(const Mesh& m, RowMatrixX3f& out) {
  const int n = m.num_vertices();
  std::vector<Vec3> sum(static_cast<std::size_t>(n), Vec3::Zero());
  std::vector<Vec3> boundary_sum(static_cast<std::size_t>(n), Vec3::Zero());
  std::vector<int> degree(static_cast<std::size_t>(n), 0), boundary_degree(degree);
  for (int e = 0; e < m.num_edges(); ++e) {
    const auto a = static_cast<std::size_t>(m.E(e, 0)), b = static_cast<std::size_t>(m.E(e, 1));
    sum[a] += m.V.row(m.E(e, 1));
    sum[b] += m.V.row(m.E(e, 0));
    ++degree[a];
    ++degree[b];
    if (m.EF(e, 1) < 0) {
      boundary_sum[a] += m.V.row(m.E(e, 1));
      boundary_sum[b] += m.V.row(m.E(e, 0));
      ++boundary_degree[a];
      ++boundary_degree[b];
    }
  }
  // A vertex whose faces are not one closed fan (a non-manifold edge: EF holds only two of its
  // faces) or one open fan keeps its place.
  const auto fan_size = [&](int v) {
    return m.vertex_face_offsets[static_cast<std::size_t>(v) + 1] -
           m.vertex_face_offsets[static_cast<std::size_t>(v)];
  };
  for (int v = 0; v < n; ++v) {
    const auto sv = static_cast<std::size_t>(v);
    const Vec3 p = m.V.row(v);
    const int k = degree[sv];
    if (boundary_degree[sv] == 0 && k >= 3 && fan_size(v) == k) {
      const float c =
          0.375f + 0.25f * std::cos(2.0f * std::numbers::pi_v<float> / static_cast<float>(k));
      const float beta = (0.625f - c * c) / static_cast<float>(k);
      out.row(v) = (1.0f - static_cast<float>(k) * beta) * p + beta * sum[sv];
    } else if (boundary_degree[sv] == 2 && fan_size(v) == k - 1) {
      out.row(v) = 0.75f * p + 0.125f * boundary_sum[sv];
    } else {
      out.row(v) = p;
    }
  }
}

}  // namespace

Mesh subdivide_loop(const Mesh& m) {
  const int n = m.num_vertices(), nf = m.num_faces();
  RowMatrixX3f V(n + m.num_edges(), 3);
  vertex_points(m, V);
  edge_points(m, V, n);
  RowMatrixX3i F(4 * static_cast<Eigen::Index>(nf), 3);
  for (int f = 0; f < nf; ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = n + m.FE(f, 0), bc = n + m.FE(f, 1), ca = n + m.FE(f, 2);
    const Eigen::Index r = 4 * static_cast<Eigen::Index>(f);
    F.row(r) << a, ab, ca;
    F.row(r + 1) << b, bc, ab;
    F.row(r + 2) << c, ca, bc;
    F.row(r + 3) << ab, bc, ca;
  }
  return build_mesh(V, F, "Loop subdivision");
}

Mesh subdivide_loop(const Mesh& mesh, int levels) {
  Mesh out = mesh;
  for (int i = 0; i < levels; ++i) out = subdivide_loop(out);
  return out;
}

}  // namespace suiboku
