#include "core/mesh/mesh.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/mesh/orientation.hpp"

namespace suiboku {
namespace {

struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= (k.y + 0x7F4A7C15ull + (h << 6) + (h >> 2)) * 0xBF58476D1CE4E5B9ull;
    h ^= (k.z + 0x94D049BBull + (h << 6) + (h >> 2)) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

// Bit pattern of a coordinate with -0 folded onto +0, so equal positions weld.
std::uint32_t coordinate_bits(float v) {
  return std::bit_cast<std::uint32_t>(v == 0.0f ? 0.0f : v);
}

void check_finite(const RowMatrixX3f& V, const std::string& source) {
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    if (!V.row(i).allFinite())
      throw file_error(source, "vertex " + std::to_string(i) +
                                   " has a coordinate that is not a finite number (NaN or inf)");
    if (V.row(i).cwiseAbs().maxCoeff() > kMaxMeshCoordinate)
      throw file_error(source, "vertex " + std::to_string(i) + " has a coordinate beyond ±1e9 (" +
                                   std::to_string(V.row(i).cwiseAbs().maxCoeff()) + ")");
  }
}

// Welds equal positions, drops degenerate faces and unused vertices.
void clean(const RowMatrixX3f& V_in, const RowMatrixX3i& F_in, RowMatrixX3f& V, RowMatrixX3i& F,
           MeshCleanReport& report) {
  const Eigen::Index n = V_in.rows();
  std::vector<int> weld(static_cast<std::size_t>(n));
  std::unordered_map<PositionKey, int, PositionKeyHash> first;
  first.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    PositionKey key{coordinate_bits(V_in(i, 0)), coordinate_bits(V_in(i, 1)),
                    coordinate_bits(V_in(i, 2))};
    auto [it, inserted] = first.try_emplace(key, static_cast<int>(i));
    weld[static_cast<std::size_t>(i)] = it->second;
    if (!inserted) ++report.welded_vertices;
  }

  std::vector<Eigen::Vector3i> faces;
  faces.reserve(static_cast<std::size_t>(F_in.rows()));
  for (Eigen::Index f = 0; f < F_in.rows(); ++f) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) t[k] = weld[static_cast<std::size_t>(F_in(f, k))];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
    const Eigen::Vector3f a = V_in.row(t[0]), b = V_in.row(t[1]), c = V_in.row(t[2]);
    if (repeated || (b - a).cross(c - a).squaredNorm() == 0.0f) {
      ++report.degenerate_faces;
      continue;
    }
    faces.push_back(t);
  }

  // Keep the original vertex order among the survivors so ids stay predictable.
  std::vector<int> remap(static_cast<std::size_t>(n), -1);
  int used = 0;
  std::vector<char> referenced(static_cast<std::size_t>(n), 0);
  for (const auto& t : faces)
    for (int k = 0; k < 3; ++k) referenced[static_cast<std::size_t>(t[k])] = 1;
  for (Eigen::Index i = 0; i < n; ++i)
    if (referenced[static_cast<std::size_t>(i)]) remap[static_cast<std::size_t>(i)] = used++;
  // Welded duplicates are never referenced, so they are not counted as unused.
  report.unused_vertices = static_cast<int>(n) - used - report.welded_vertices;

  V.resize(used, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    if (remap[static_cast<std::size_t>(i)] >= 0)
      V.row(remap[static_cast<std::size_t>(i)]) = V_in.row(i);
  F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      F(static_cast<Eigen::Index>(f), k) = remap[static_cast<std::size_t>(faces[f][k])];
}

// Interleaves the low 10 bits of x, y, z (a Morton code): nearby cells get nearby codes.
std::uint32_t morton3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  const auto spread = [](std::uint32_t v) {
    v &= 0x3FF;
    v = (v | (v << 16)) & 0x030000FF;
    v = (v | (v << 8)) & 0x0300F00F;
    v = (v | (v << 4)) & 0x030C30C3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
  };
  return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

// Renumbers vertices and faces along a Morton curve through space, so that every per-face or
// per-vertex loop (line extraction, rasterization) walks memory in order instead of jumping
// around as scanned meshes' orderings do. The geometry is unchanged.
void reorder_for_locality(RowMatrixX3f& V, RowMatrixX3i& F) {
  const Eigen::Vector3f lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const Eigen::Vector3f scale = (1023.0f / (hi - lo).array().max(1e-30f)).matrix();
  const auto code = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f q = (p - lo).cwiseProduct(scale);
    return morton3(static_cast<std::uint32_t>(q.x()), static_cast<std::uint32_t>(q.y()),
                   static_cast<std::uint32_t>(q.z()));
  };
  const auto sorted_order = [](std::vector<std::uint64_t>& keys) {
    std::sort(keys.begin(), keys.end());
    std::vector<int> order(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
      order[i] = static_cast<int>(keys[i] & 0xFFFFFFFFu);
    return order;
  };
  std::vector<std::uint64_t> keys(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    keys[static_cast<std::size_t>(i)] =
        (std::uint64_t{code(V.row(i))} << 32) | static_cast<std::uint64_t>(i);
  const std::vector<int> vorder = sorted_order(keys);
  std::vector<int> new_id(vorder.size());
  RowMatrixX3f V2(V.rows(), 3);
  for (std::size_t k = 0; k < vorder.size(); ++k) {
    new_id[static_cast<std::size_t>(vorder[k])] = static_cast<int>(k);
    V2.row(static_cast<Eigen::Index>(k)) = V.row(vorder[k]);
  }
  keys.resize(static_cast<std::size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3f c = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0f;
    keys[static_cast<std::size_t>(f)] =
        (std::uint64_t{code(c)} << 32) | static_cast<std::uint64_t>(f);
  }
  const std::vector<int> forder = sorted_order(keys);
  RowMatrixX3i F2(F.rows(), 3);
  for (std::size_t k = 0; k < forder.size(); ++k)
    for (int j = 0; j < 3; ++j)
      F2(static_cast<Eigen::Index>(k), j) = new_id[static_cast<std::size_t>(F(forder[k], j))];
  V = std::move(V2);
  F = std::move(F2);
}

// Max (1999) weights: each corner adds the face's cross product over |a|²|b|².
void compute_normals(Mesh& m) {
  const int nf = m.num_faces();
  m.N = RowMatrixX3f::Zero(m.num_vertices(), 3);
  m.FN.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3f p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
    const Eigen::Vector3f a = p0 - p1, b = p1 - p2, c = p2 - p0;
    const Eigen::Vector3f fn = a.cross(b);
    m.FN.row(f) = fn.normalized();
    const float l2a = a.squaredNorm(), l2b = b.squaredNorm(), l2c = c.squaredNorm();
    m.N.row(m.F(f, 0)) += fn * (1.0f / (l2a * l2c));
    m.N.row(m.F(f, 1)) += fn * (1.0f / (l2b * l2a));
    m.N.row(m.F(f, 2)) += fn * (1.0f / (l2c * l2b));
  }
  // Where the weighted face normals cancel (a vertex between faces folded back onto each other)
  // the normal of its first face stands in, so that no later stage meets a zero vector.
  std::vector<int> first_face(static_cast<std::size_t>(m.num_vertices()), -1);
  for (int f = nf - 1; f >= 0; --f)
    for (int k = 0; k < 3; ++k) first_face[static_cast<std::size_t>(m.F(f, k))] = f;
  for (int v = 0; v < m.num_vertices(); ++v) {
    const float len = m.N.row(v).norm();
    if (len > 0.0f && std::isfinite(len))
      m.N.row(v) /= len;
    else
      m.N.row(v) = m.FN.row(first_face[static_cast<std::size_t>(v)]);
  }
}

// Mixed Voronoi areas (Meyer et al. 2003), as trimesh2 splits them.
void compute_point_areas(Mesh& m) {
  const int nf = m.num_faces();
  m.point_area = Eigen::VectorXf::Zero(m.num_vertices());
  m.corner_area.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3f p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
    // e[k] is the edge opposite corner k.
    const Eigen::Vector3f e[3] = {p2 - p1, p0 - p2, p1 - p0};
    const float area = 0.5f * e[0].cross(e[1]).norm();
    const float l2[3] = {e[0].squaredNorm(), e[1].squaredNorm(), e[2].squaredNorm()};
    const float ew[3] = {l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
                         l2[2] * (l2[0] + l2[1] - l2[2])};
    float ca[3];
    if (ew[0] <= 0.0f) {
      ca[1] = -0.25f * l2[2] * area / e[0].dot(e[2]);
      ca[2] = -0.25f * l2[1] * area / e[0].dot(e[1]);
      ca[0] = area - ca[1] - ca[2];
    } else if (ew[1] <= 0.0f) {
      ca[2] = -0.25f * l2[0] * area / e[1].dot(e[0]);
      ca[0] = -0.25f * l2[2] * area / e[1].dot(e[2]);
      ca[1] = area - ca[2] - ca[0];
    } else if (ew[2] <= 0.0f) {
      ca[0] = -0.25f * l2[1] * area / e[2].dot(e[1]);
      ca[1] = -0.25f * l2[0] * area / e[2].dot(e[0]);
      ca[2] = area - ca[0] - ca[1];
    } else {
      const float scale = 0.5f * area / (ew[0] + ew[1] + ew[2]);
      for (int k = 0; k < 3; ++k) ca[k] = scale * (ew[(k + 1) % 3] + ew[(k + 2) % 3]);
    }
    for (int k = 0; k < 3; ++k) {
      m.corner_area(f, k) = ca[k];
      m.point_area[m.F(f, k)] += ca[k];
    }
  }
}

struct HalfEdge {
  int lo, hi, face, corner;
};

// Every face's half-edges sorted by (lo, hi, face) in linear time: a counting sort by lo, stable
// in face order, then each lo's few half-edges by hi (a comparison sort of 3·nf structs was half
// of build_mesh).
std::vector<HalfEdge> sorted_half_edges(const Mesh& m) {
  const int nf = m.num_faces(), nv = m.num_vertices();
  std::vector<int> group(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      ++group[static_cast<std::size_t>(std::min(m.F(f, k), m.F(f, (k + 1) % 3))) + 1];
  std::partial_sum(group.begin(), group.end(), group.begin());
  std::vector<HalfEdge> half(static_cast<std::size_t>(nf) * 3);
  {
    std::vector<int> fill(group.begin(), group.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3), lo = std::min(a, b);
        half[static_cast<std::size_t>(fill[static_cast<std::size_t>(lo)]++)] = {lo, std::max(a, b),
                                                                                f, k};
      }
  }
  const auto by_hi_then_face = [](const HalfEdge& x, const HalfEdge& y) {
    return x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
  };
  for (int v = 0; v < nv; ++v)
    std::sort(half.begin() + group[static_cast<std::size_t>(v)],
              half.begin() + group[static_cast<std::size_t>(v) + 1], by_hi_then_face);
  return half;
}

// Merges each run of equal (lo, hi) half-edges into one edge and fills FE, E, EF,
// non_manifold_edges and boundary_edges; returns whether every two-face edge is crossed in
// opposite directions by its faces (the orientation is consistent).
bool merge_half_edges(Mesh& m, const std::vector<HalfEdge>& half) {
  std::vector<Eigen::Vector4i> edges;  // lo, hi, face0, face1
  edges.reserve(half.size() / 2 + 16);
  m.FE.resize(m.num_faces(), 3);
  m.non_manifold_edges = 0;
  bool oriented = true;
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    if (j - i == 2) {
      const bool forward0 = m.F(half[i].face, half[i].corner) == half[i].lo;
      const bool forward1 = m.F(half[i + 1].face, half[i + 1].corner) == half[i + 1].lo;
      oriented = oriented && forward0 != forward1;
    }
    const int id = static_cast<int>(edges.size());
    edges.emplace_back(half[i].lo, half[i].hi, half[i].face, j - i > 1 ? half[i + 1].face : -1);
    if (j - i > 2) ++m.non_manifold_edges;
    for (std::size_t h = i; h < j; ++h) m.FE(half[h].face, half[h].corner) = id;
    i = j;
  }
  m.E.resize(static_cast<Eigen::Index>(edges.size()), 2);
  m.EF.resize(static_cast<Eigen::Index>(edges.size()), 2);
  m.boundary_edges.clear();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    m.E.row(r) << edges[i][0], edges[i][1];
    m.EF.row(r) << edges[i][2], edges[i][3];
    if (edges[i][3] < 0) m.boundary_edges.push_back(static_cast<int>(i));
  }
  return oriented;
}

// Six times the enclosed volume, in double: positive when the faces wind outwards.
double six_times_volume(const Mesh& m) {
  double volume = 0.0;
  for (int f = 0; f < m.num_faces(); ++f)
    volume += Eigen::Vector3d(m.V.row(m.F(f, 0)).cast<double>())
                  .dot(Eigen::Vector3d(m.V.row(m.F(f, 1)).cast<double>())
                           .cross(Eigen::Vector3d(m.V.row(m.F(f, 2)).cast<double>())));
  return volume;
}

// Each vertex's faces (CSR, in face order) and, per entry, the face's other two vertices in
// winding order.
void compute_vertex_faces(Mesh& m) {
  const int nf = m.num_faces(), nv = m.num_vertices();
  m.vertex_face_offsets.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++m.vertex_face_offsets[static_cast<std::size_t>(m.F(f, k)) + 1];
  std::partial_sum(m.vertex_face_offsets.begin(), m.vertex_face_offsets.end(),
                   m.vertex_face_offsets.begin());
  m.vertex_faces.resize(static_cast<std::size_t>(nf) * 3);
  std::vector<int> fill(m.vertex_face_offsets.begin(), m.vertex_face_offsets.end() - 1);
  m.vertex_face_opposite.resize(m.vertex_faces.size());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(m.F(f, k))]++);
      m.vertex_faces[slot] = f;
      m.vertex_face_opposite[slot] = Eigen::Vector2i(m.F(f, (k + 1) % 3), m.F(f, (k + 2) % 3));
    }
}

void compute_adjacency(Mesh& m) {
  const bool oriented = merge_half_edges(m, sorted_half_edges(m));
  const double volume = six_times_volume(m);
  m.closed_outward =
      oriented && m.boundary_edges.empty() && m.non_manifold_edges == 0 && volume > 0.0;
  compute_vertex_faces(m);
}

void compute_bounding_sphere(Mesh& m) {
  const Eigen::Vector3f lo = m.V.colwise().minCoeff(), hi = m.V.colwise().maxCoeff();
  m.center = 0.5f * (lo + hi);
  m.radius = std::sqrt((m.V.rowwise() - m.center.transpose()).rowwise().squaredNorm().maxCoeff());
}

}  // namespace

Mesh build_mesh(const RowMatrixX3f& V, const RowMatrixX3i& F, const std::string& source,
                MeshCleanReport* report) {
  check_finite(V, source);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw file_error(source, "face " + std::to_string(f) + " refers to vertex " +
                                     std::to_string(F(f, k)) + ", but there are only " +
                                     std::to_string(V.rows()) + " vertices");
  MeshCleanReport local;
  Mesh m;
  clean(V, F, m.V, m.F, local);
  if (m.F.rows() == 0)
    throw file_error(source, "no triangles (" + std::to_string(F.rows()) + " faces read, " +
                                 std::to_string(local.degenerate_faces) + " of them degenerate)");
  reorder_for_locality(m.V, m.F);
  compute_adjacency(m);
  const OrientationReport orientation = orient_faces_outward(m);
  if (orientation.flipped_faces > 0) compute_adjacency(m);  // the flipped faces' corners moved
  local.flipped_faces = orientation.flipped_faces;
  local.non_orientable_edges = orientation.non_orientable_edges;
  compute_normals(m);
  compute_point_areas(m);
  compute_bounding_sphere(m);
  if (!(m.radius > 0.0f)) throw file_error(source, "all vertices are at one point");
  if (report) *report = local;
  return m;
}

}  // namespace suiboku
