#include "core/mesh/mesh_smoothing.hpp"

#include <vector>

namespace suiboku {
namespace {

// One umbrella step: every vertex moves by `step` times the offset to its neighbours' centroid.
// Boundary vertices stay put, so open rims do not creep.
void umbrella_step(const Mesh& m, const std::vector<std::vector<int>>& neighbours,
                   const std::vector<char>& fixed, float step, RowMatrixX3f& V) {
  RowMatrixX3f next = V;
  for (int v = 0; v < m.num_vertices(); ++v) {
    const auto& nb = neighbours[static_cast<std::size_t>(v)];
    if (fixed[static_cast<std::size_t>(v)] || nb.empty()) continue;
    Eigen::RowVector3f centroid = Eigen::RowVector3f::Zero();
    for (int u : nb) centroid += V.row(u);
    centroid /= static_cast<float>(nb.size());
    next.row(v) += step * (centroid - V.row(v));
  }
  V = std::move(next);
}

}  // namespace

Mesh smooth_mesh(const Mesh& m, const SmoothingOptions& options) {
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(m.num_vertices()));
  for (int e = 0; e < m.num_edges(); ++e) {
    neighbours[static_cast<std::size_t>(m.E(e, 0))].push_back(m.E(e, 1));
    neighbours[static_cast<std::size_t>(m.E(e, 1))].push_back(m.E(e, 0));
  }
  std::vector<char> fixed(static_cast<std::size_t>(m.num_vertices()), 0);
  for (int e : m.boundary_edges)
    fixed[static_cast<std::size_t>(m.E(e, 0))] = fixed[static_cast<std::size_t>(m.E(e, 1))] = 1;
  RowMatrixX3f V = m.V;
  for (int i = 0; i < options.iterations; ++i) {
    umbrella_step(m, neighbours, fixed, options.lambda, V);
    umbrella_step(m, neighbours, fixed, options.mu, V);
  }
  return build_mesh(V, m.F, "smoothed mesh");
}

}  // namespace suiboku
