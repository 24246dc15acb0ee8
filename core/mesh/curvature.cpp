#include "core/mesh/curvature.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/parallel.hpp"

namespace suiboku {
namespace {

using Vec3 = Eigen::Vector3f;

// Rotates the frame (u, v) rigidly, about the axis of the smallest rotation taking its normal
// u × v onto `normal`, so that the frame becomes tangent to `normal`.
void rotate_frame(const Vec3& u, const Vec3& v, const Vec3& normal, Vec3& ru, Vec3& rv) {
  const Vec3 old_normal = u.cross(v);
  const float ndot = old_normal.dot(normal);
  if (ndot <= -1.0f) {
    ru = -u;
    rv = -v;
    return;
  }
  const Vec3 perp_old = normal - ndot * old_normal;
  const Vec3 dperp = (old_normal + normal) / (1.0f + ndot);
  ru = u - dperp * perp_old.dot(u);
  rv = v - dperp * perp_old.dot(v);
}

// Coordinates (x1, x2) and (y1, y2) of the new frame's axes in the old frame, after aligning
// the new frame with the old one's plane.
struct FrameChange {
  float u1, v1, u2, v2;
};
FrameChange frame_change(const Vec3& old_u, const Vec3& old_v, const Vec3& new_u,
                         const Vec3& new_v) {
  Vec3 ru, rv;
  rotate_frame(new_u, new_v, old_u.cross(old_v), ru, rv);
  return {ru.dot(old_u), ru.dot(old_v), rv.dot(old_u), rv.dot(old_v)};
}

// Second fundamental form (ku, kuv, kv) re-expressed in another frame.
Eigen::Vector3f transform_form2(const FrameChange& c, const Eigen::Vector3f& k) {
  return {k[0] * c.u1 * c.u1 + k[1] * (2.0f * c.u1 * c.v1) + k[2] * c.v1 * c.v1,
          k[0] * c.u1 * c.u2 + k[1] * (c.u1 * c.v2 + c.u2 * c.v1) + k[2] * c.v1 * c.v2,
          k[0] * c.u2 * c.u2 + k[1] * (2.0f * c.u2 * c.v2) + k[2] * c.v2 * c.v2};
}

// Symmetric cubic form (C111, C112, C122, C222) re-expressed in another frame.
Eigen::Vector4f transform_form3(const FrameChange& c, const Eigen::Vector4f& d) {
  const float u1 = c.u1, v1 = c.v1, u2 = c.u2, v2 = c.v2;
  return {d[0] * u1 * u1 * u1 + d[1] * 3.0f * u1 * u1 * v1 + d[2] * 3.0f * u1 * v1 * v1 +
              d[3] * v1 * v1 * v1,
          d[0] * u1 * u1 * u2 + d[1] * (u1 * u1 * v2 + 2.0f * u2 * u1 * v1) +
              d[2] * (u2 * v1 * v1 + 2.0f * u1 * v1 * v2) + d[3] * v1 * v1 * v2,
          d[0] * u1 * u2 * u2 + d[1] * (u2 * u2 * v1 + 2.0f * u1 * u2 * v2) +
              d[2] * (u1 * v2 * v2 + 2.0f * u2 * v2 * v1) + d[3] * v1 * v2 * v2,
          d[0] * u2 * u2 * u2 + d[1] * 3.0f * u2 * u2 * v2 + d[2] * 3.0f * u2 * v2 * v2 +
              d[3] * v2 * v2 * v2};
}

struct FaceFrame {
  Vec3 e[3];  // e[j]: edge opposite corner j, from corner j+1 to corner j+2
  Vec3 t, b;
};
FaceFrame face_frame(const Mesh& m, int f) {
  const Vec3 p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
  FaceFrame fr{{p2 - p1, p0 - p2, p1 - p0}, {}, {}};
  fr.t = fr.e[0].normalized();
  const Vec3 n = fr.e[0].cross(fr.e[1]).normalized();
  fr.b = n.cross(fr.t);
  return fr;
}

}  // namespace

float feature_size(const Eigen::VectorXf& k1, const Eigen::VectorXf& k2, float radius) {
  std::vector<float> samples;
  samples.reserve(static_cast<std::size_t>(k1.size() + k2.size()));
  for (Eigen::Index i = 0; i < k1.size(); ++i) {
    samples.push_back(std::abs(k1[i]));
    samples.push_back(std::abs(k2[i]));
  }
  const float cap = 0.05f * radius;
  if (samples.empty()) return cap;
  const auto nth = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 10);
  std::nth_element(samples.begin(), nth, samples.end());
  const float k10 = *nth;
  return k10 > 0.0f ? std::min(0.01f / k10, cap) : cap;
}

namespace {

// Every loop below runs over the cores from this many vertices (about a quarter of the bunny's:
// docs/benchmarks.md, "Parallel from a quarter of the bunny"). Sums over a vertex's faces are
// gathered in face order, as the serial scatter over the faces adds them: the result is the serial
// one, bit for bit (tests/core/mesh/test_curvature.cpp compares the two).
constexpr int kParallelFrom = 10'000;
constexpr int kGrain = 8192;

template <typename Fn>
void for_vertices(const Mesh& m, const Fn& fn) {
  parallel_chunks(
      m.num_vertices(), kGrain,
      [&](int begin, int end, int) {
        for (int v = begin; v < end; ++v) fn(v);
      },
      kParallelFrom);
}

template <typename Fn>
void for_faces(const Mesh& m, const Fn& fn) {
  parallel_chunks(
      m.num_faces(), kGrain,
      [&](int begin, int end, int) {
        for (int f = begin; f < end; ++f) fn(f);
      },
      2 * kParallelFrom);
}

// The corner of face f that is vertex v.
int corner_of(const Mesh& m, int f, int v) {
  return m.F(f, 0) == v ? 0 : (m.F(f, 1) == v ? 1 : 2);
}

// out.row(v) += Σ over v's fitted faces f, in face order, of (corner area / point area) ·
// term(the change from f's frame to v's, f): the per-face fits gathered at the vertices.
template <typename Rows, typename Term>
void gather_at_vertices(const Mesh& m, const Curvature& c, const std::vector<FaceFrame>& frames,
                        const std::vector<char>& fitted, Rows& out, const Term& term) {
  for_vertices(m, [&](int v) {
    if (!(m.point_area[v] > 0.0f)) return;
    const auto sv = static_cast<std::size_t>(v);
    for (int o = m.vertex_face_offsets[sv]; o < m.vertex_face_offsets[sv + 1]; ++o) {
      const int f = m.vertex_faces[static_cast<std::size_t>(o)];
      const auto sf = static_cast<std::size_t>(f);
      if (!fitted[sf]) continue;
      const FrameChange ch = frame_change(frames[sf].t, frames[sf].b, c.e1.row(v), c.e2.row(v));
      out.row(v) += (m.corner_area(f, corner_of(m, f, v)) / m.point_area[v]) * term(ch, sf);
    }
  });
}

// Starting frame per vertex: an incident edge, made tangent (the edge to the next corner in the
// vertex's last face).
void initial_frames(const Mesh& m, Curvature& c) {
  const int nv = m.num_vertices();
  c.e1.resize(nv, 3);
  c.e2.resize(nv, 3);
  for_vertices(m, [&](int v) {
    const auto last =
        static_cast<std::size_t>(m.vertex_face_offsets[static_cast<std::size_t>(v) + 1]) - 1;
    const Vec3 edge = Vec3(m.V.row(m.vertex_face_opposite[last][0])) - Vec3(m.V.row(v));
    const Vec3 n = m.N.row(v);
    const Vec3 e1 = edge.cross(n).normalized();
    c.e1.row(v) = e1;
    c.e2.row(v) = n.cross(e1);
  });
}

// One face's least-squares second fundamental form, in its frame, from the normal differences
// along its edges; false where the fit fails.
bool face_second_form(const Mesh& m, const FaceFrame& fr, int f, Eigen::Vector3f& sff) {
  Eigen::Matrix3f w = Eigen::Matrix3f::Zero();
  Eigen::Vector3f rhs = Eigen::Vector3f::Zero();
  for (int j = 0; j < 3; ++j) {
    const float u = fr.e[j].dot(fr.t), v = fr.e[j].dot(fr.b);
    w(0, 0) += u * u;
    w(0, 1) += u * v;
    w(2, 2) += v * v;
    const Vec3 dn = Vec3(m.N.row(m.F(f, (j + 2) % 3))) - Vec3(m.N.row(m.F(f, (j + 1) % 3)));
    const float dnu = dn.dot(fr.t), dnv = dn.dot(fr.b);
    rhs[0] += dnu * u;
    rhs[1] += dnu * v + dnv * u;
    rhs[2] += dnv * v;
  }
  w(1, 1) = w(0, 0) + w(2, 2);
  w(1, 2) = w(0, 1);
  w(1, 0) = w(0, 1);
  w(2, 1) = w(1, 2);
  const Eigen::LLT<Eigen::Matrix3f> llt(w);
  if (llt.info() != Eigen::Success) return false;
  sff = llt.solve(rhs);
  return sff.allFinite();
}

// The faces' forms pushed to the corners' frames with Voronoi weights. Returns (ku, kuv, kv) in
// each vertex frame. Serial: a scatter over the faces (no per-face storage: the faster on the
// bunny); over the cores: per-face forms, then each vertex gathers its faces in face order, the
// same sums in the same order.
RowMatrixX3f vertex_second_forms_serial(const Mesh& m, const Curvature& c,
                                        const std::vector<FaceFrame>& frames) {
  RowMatrixX3f form2 = RowMatrixX3f::Zero(m.num_vertices(), 3);
  for (int f = 0; f < m.num_faces(); ++f) {
    const FaceFrame& fr = frames[static_cast<std::size_t>(f)];
    Eigen::Vector3f sff;
    if (!face_second_form(m, fr, f, sff)) continue;
    for (int j = 0; j < 3; ++j) {
      const int vj = m.F(f, j);
      if (!(m.point_area[vj] > 0.0f)) continue;
      const FrameChange ch = frame_change(fr.t, fr.b, c.e1.row(vj), c.e2.row(vj));
      form2.row(vj) += (m.corner_area(f, j) / m.point_area[vj]) * transform_form2(ch, sff);
    }
  }
  return form2;
}

RowMatrixX3f vertex_second_forms(const Mesh& m, const Curvature& c,
                                 const std::vector<FaceFrame>& frames) {
  std::vector<Eigen::Vector3f> sff(static_cast<std::size_t>(m.num_faces()));
  std::vector<char> ok(sff.size());
  for_faces(m, [&](int f) {
    const auto sf = static_cast<std::size_t>(f);
    ok[sf] = face_second_form(m, frames[sf], f, sff[sf]) ? 1 : 0;
  });
  RowMatrixX3f form2 = RowMatrixX3f::Zero(m.num_vertices(), 3);
  gather_at_vertices(m, c, frames, ok, form2, [&](const FrameChange& ch, std::size_t sf) {
    return transform_form2(ch, sff[sf]).transpose().eval();
  });
  return form2;
}

// Diagonalise with one Jacobi rotation; order so |k1| ≥ |k2|.
void principal_directions(const Mesh& m, const RowMatrixX3f& form2, Curvature& c) {
  c.k1 = Eigen::VectorXf::Zero(m.num_vertices());
  c.k2 = Eigen::VectorXf::Zero(m.num_vertices());
  for_vertices(m, [&](int v) {
    const Vec3 n = m.N.row(v);
    Vec3 ru, rv;
    rotate_frame(c.e1.row(v), c.e2.row(v), n, ru, rv);
    const float ku = form2(v, 0), kuv = form2(v, 1), kv = form2(v, 2);
    float cs = 1.0f, sn = 0.0f, tt = 0.0f;
    if (kuv != 0.0f) {
      const float h = 0.5f * (kv - ku) / kuv;
      tt = h < 0.0f ? 1.0f / (h - std::sqrt(1.0f + h * h)) : 1.0f / (h + std::sqrt(1.0f + h * h));
      cs = 1.0f / std::sqrt(1.0f + tt * tt);
      sn = tt * cs;
    }
    float k1 = ku - tt * kuv, k2 = kv + tt * kuv;
    Vec3 e1;
    if (std::abs(k1) >= std::abs(k2)) {
      e1 = cs * ru - sn * rv;
    } else {
      std::swap(k1, k2);
      e1 = sn * ru + cs * rv;
    }
    c.k1[v] = k1;
    c.k2[v] = k2;
    c.e1.row(v) = e1;
    c.e2.row(v) = n.cross(e1);
  });
}

// The least-squares system for a face's curvature derivative C from the change of the second
// fundamental form `fcurv` (in the face frame) along its edges.
Eigen::Vector4f face_derivative(const FaceFrame& fr, const Eigen::Vector3f (&fcurv)[3], bool& ok) {
  Eigen::Matrix4f w = Eigen::Matrix4f::Zero();
  Eigen::Vector4f rhs = Eigen::Vector4f::Zero();
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3f d = fcurv[(j + 2) % 3] - fcurv[(j + 1) % 3];
    const float u = fr.e[j].dot(fr.t), v = fr.e[j].dot(fr.b);
    const float u2 = u * u, v2 = v * v, uv = u * v;
    w(0, 0) += u2;
    w(0, 1) += uv;
    w(1, 1) += 2.0f * u2 + v2;
    w(1, 2) += 2.0f * uv;
    w(2, 2) += u2 + 2.0f * v2;
    w(2, 3) += uv;
    w(3, 3) += v2;
    rhs[0] += u * d[0];
    rhs[1] += v * d[0] + 2.0f * u * d[1];
    rhs[2] += 2.0f * v * d[1] + u * d[2];
    rhs[3] += v * d[2];
  }
  w(1, 0) = w(0, 1);
  w(2, 1) = w(1, 2);
  w(3, 2) = w(2, 3);
  const Eigen::LLT<Eigen::Matrix4f> llt(w);
  ok = llt.info() == Eigen::Success;
  if (!ok) return Eigen::Vector4f::Zero();
  const Eigen::Vector4f C = llt.solve(rhs);
  ok = C.allFinite();
  return C;
}

// Curvature derivative: per face, C from face_derivative, pushed to the vertices like the
// curvature (serial scatter, or parallel gather, as above).
void curvature_derivatives_serial(const Mesh& m, const std::vector<FaceFrame>& frames,
                                  Curvature& c) {
  c.dcurv = RowMatrixX4f::Zero(m.num_vertices(), 4);
  for (int f = 0; f < m.num_faces(); ++f) {
    const FaceFrame& fr = frames[static_cast<std::size_t>(f)];
    Eigen::Vector3f fcurv[3];
    for (int j = 0; j < 3; ++j) {
      const int vj = m.F(f, j);
      const FrameChange ch = frame_change(c.e1.row(vj), c.e2.row(vj), fr.t, fr.b);
      fcurv[j] = transform_form2(ch, Eigen::Vector3f(c.k1[vj], 0.0f, c.k2[vj]));
    }
    bool ok = false;
    const Eigen::Vector4f C = face_derivative(fr, fcurv, ok);
    if (!ok) continue;
    for (int j = 0; j < 3; ++j) {
      const int vj = m.F(f, j);
      if (!(m.point_area[vj] > 0.0f)) continue;
      const FrameChange ch = frame_change(fr.t, fr.b, c.e1.row(vj), c.e2.row(vj));
      c.dcurv.row(vj) +=
          (m.corner_area(f, j) / m.point_area[vj]) * transform_form3(ch, C).transpose();
    }
  }
}

void curvature_derivatives(const Mesh& m, const std::vector<FaceFrame>& frames, Curvature& c) {
  std::vector<Eigen::Vector4f> C(static_cast<std::size_t>(m.num_faces()));
  std::vector<char> ok(C.size());
  for_faces(m, [&](int f) {
    const auto sf = static_cast<std::size_t>(f);
    const FaceFrame& fr = frames[sf];
    Eigen::Vector3f fcurv[3];
    for (int j = 0; j < 3; ++j) {
      const int vj = m.F(f, j);
      const FrameChange ch = frame_change(c.e1.row(vj), c.e2.row(vj), fr.t, fr.b);
      fcurv[j] = transform_form2(ch, Eigen::Vector3f(c.k1[vj], 0.0f, c.k2[vj]));
    }
    bool fit = false;
    C[sf] = face_derivative(fr, fcurv, fit);
    ok[sf] = fit ? 1 : 0;
  });
  c.dcurv = RowMatrixX4f::Zero(m.num_vertices(), 4);
  gather_at_vertices(m, c, frames, ok, c.dcurv, [&](const FrameChange& ch, std::size_t sf) {
    return transform_form3(ch, C[sf]).transpose().eval();
  });
}

}  // namespace

Curvature compute_curvature(const Mesh& m) {
  Curvature c;
  initial_frames(m, c);
  std::vector<FaceFrame> frames(static_cast<std::size_t>(m.num_faces()));
  for_faces(m, [&](int f) { frames[static_cast<std::size_t>(f)] = face_frame(m, f); });
  const bool parallel = m.num_vertices() >= kParallelFrom && cv::getNumThreads() > 1;
  const RowMatrixX3f form2 =
      parallel ? vertex_second_forms(m, c, frames) : vertex_second_forms_serial(m, c, frames);
  principal_directions(m, form2, c);
  if (parallel)
    curvature_derivatives(m, frames, c);
  else
    curvature_derivatives_serial(m, frames, c);
  c.feature_size = feature_size(c.k1, c.k2, m.radius);
  return c;
}

}  // namespace suiboku
