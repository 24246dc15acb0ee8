#include "core/mesh/orientation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace suiboku {
namespace {

// The corner k of face f whose edge (F(f,k) → F(f,k+1)) is e.
int corner_of_edge(const Mesh& m, int f, int e) {
  for (int k = 0; k < 3; ++k)
    if (m.FE(f, k) == e) return k;
  return 0;  // unreachable for an adjacency built from this F
}

// Whether face f, flipped or not, runs along edge e from E(e,0) to E(e,1).
bool runs_forward(const Mesh& m, int f, int e, bool flipped) {
  const bool forward = m.F(f, corner_of_edge(m, f, e)) == m.E(e, 0);
  return forward != flipped;
}

struct Walk {
  std::vector<int> component;  // per face
  std::vector<char> flip;      // per face
  int components = 0;
  int conflicts = 0;
};

// Step 1: one breadth-first walk per component across two-face edges.
Walk walk_components(const Mesh& m) {
  const int nf = m.num_faces();
  std::vector<int> faces_on_edge(static_cast<std::size_t>(m.num_edges()), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++faces_on_edge[static_cast<std::size_t>(m.FE(f, k))];
  Walk w;
  w.component.assign(static_cast<std::size_t>(nf), -1);
  w.flip.assign(static_cast<std::size_t>(nf), 0);
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(nf));
  for (int seed = 0; seed < nf; ++seed) {
    if (w.component[static_cast<std::size_t>(seed)] >= 0) continue;
    const int c = w.components++;
    w.component[static_cast<std::size_t>(seed)] = c;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int k = 0; k < 3; ++k) {
        const int e = m.FE(f, k);
        if (faces_on_edge[static_cast<std::size_t>(e)] != 2) continue;  // boundary, non-manifold
        const int g = m.EF(e, 0) == f ? m.EF(e, 1) : m.EF(e, 0);
        const bool f_forward = runs_forward(m, f, e, w.flip[static_cast<std::size_t>(f)] != 0);
        auto& g_component = w.component[static_cast<std::size_t>(g)];
        if (g_component < 0) {
          g_component = c;
          // g must run the other way: flip it when, as stored, it runs the same way as f.
          w.flip[static_cast<std::size_t>(g)] = runs_forward(m, g, e, false) == f_forward;
          queue.push_back(g);
        }
      }
    }
  }
  for (int e = 0; e < m.num_edges(); ++e) {  // what the walk could not make consistent
    if (faces_on_edge[static_cast<std::size_t>(e)] != 2) continue;
    const int f = m.EF(e, 0), g = m.EF(e, 1);
    w.conflicts += runs_forward(m, f, e, w.flip[static_cast<std::size_t>(f)] != 0) ==
                   runs_forward(m, g, e, w.flip[static_cast<std::size_t>(g)] != 0);
  }
  return w;
}

// Step 2: per component, whether its faces (after the walk's flips) face away from its centroid.
std::vector<char> inward_components(const Mesh& m, const Walk& w) {
  const auto nc = static_cast<std::size_t>(w.components);
  std::vector<double> area(nc, 0.0);
  std::vector<Eigen::Vector3d> weighted(nc, Eigen::Vector3d::Zero());
  const auto corner = [&](int f, int k) -> Eigen::Vector3d {
    return m.V.row(m.F(f, k)).cast<double>();
  };
  for (int f = 0; f < m.num_faces(); ++f) {
    const auto c = static_cast<std::size_t>(w.component[static_cast<std::size_t>(f)]);
    const Eigen::Vector3d p0 = corner(f, 0), p1 = corner(f, 1), p2 = corner(f, 2);
    const double a = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    area[c] += a;
    weighted[c] += a * (p0 + p1 + p2) / 3.0;
  }
  std::vector<Eigen::Vector3d> centroid(nc);
  for (std::size_t c = 0; c < nc; ++c)
    centroid[c] = area[c] > 0.0 ? Eigen::Vector3d(weighted[c] / area[c]) : Eigen::Vector3d::Zero();
  std::vector<double> facing(nc, 0.0), extent(nc, 0.0);
  for (int f = 0; f < m.num_faces(); ++f) {
    const auto c = static_cast<std::size_t>(w.component[static_cast<std::size_t>(f)]);
    const Eigen::Vector3d p0 = corner(f, 0) - centroid[c], p1 = corner(f, 1) - centroid[c],
                          p2 = corner(f, 2) - centroid[c];
    const double six_volume = p0.dot(p1.cross(p2));
    facing[c] += w.flip[static_cast<std::size_t>(f)] ? -six_volume : six_volume;
    extent[c] = std::max({extent[c], p0.norm(), p1.norm(), p2.norm()});
  }
  std::vector<char> inward(nc, 0);
  for (std::size_t c = 0; c < nc; ++c)
    inward[c] = facing[c] < 0.0 && -facing[c] > 1e-3 * area[c] * extent[c];
  return inward;
}

}  // namespace

OrientationReport orient_faces_outward(Mesh& m) {
  const Walk w = walk_components(m);
  const std::vector<char> inward = inward_components(m, w);
  OrientationReport report;
  report.components = w.components;
  report.non_orientable_edges = w.conflicts;
  for (int f = 0; f < m.num_faces(); ++f) {
    const bool flip =
        (w.flip[static_cast<std::size_t>(f)] != 0) !=
        (inward[static_cast<std::size_t>(w.component[static_cast<std::size_t>(f)])] != 0);
    if (!flip) continue;
    std::swap(m.F(f, 1), m.F(f, 2));
    ++report.flipped_faces;
  }
  return report;
}

}  // namespace suiboku
