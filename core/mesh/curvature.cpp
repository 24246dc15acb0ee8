#include "core/mesh/curvature.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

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

// Starting frame per vertex: an incident edge, made tangent.
void initial_frames(const Mesh& m, Curvature& c) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  c.e1.resize(nv, 3);
  c.e2.resize(nv, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      c.e1.row(m.F(f, k)) = m.V.row(m.F(f, (k + 1) % 3)) - m.V.row(m.F(f, k));
  for (int v = 0; v < nv; ++v) {
    const Vec3 n = m.N.row(v);
    const Vec3 e1 = Vec3(c.e1.row(v)).cross(n).normalized();
    c.e1.row(v) = e1;
    c.e2.row(v) = n.cross(e1);
  }
}

// Per face: least-squares second fundamental form from the normal differences along edges,
// pushed to the corners' frames with Voronoi weights. Returns (ku, kuv, kv) in each vertex frame.
RowMatrixX3f vertex_second_forms(const Mesh& m, const Curvature& c,
                                 const std::vector<FaceFrame>& frames) {
  RowMatrixX3f form2 = RowMatrixX3f::Zero(m.num_vertices(), 3);
  for (int f = 0; f < m.num_faces(); ++f) {
    const FaceFrame& fr = frames[static_cast<std::size_t>(f)];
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
    if (llt.info() != Eigen::Success) continue;
    const Eigen::Vector3f sff = llt.solve(rhs);
    if (!sff.allFinite()) continue;
    for (int j = 0; j < 3; ++j) {
      const int vj = m.F(f, j);
      if (!(m.point_area[vj] > 0.0f)) continue;
      const FrameChange ch = frame_change(fr.t, fr.b, c.e1.row(vj), c.e2.row(vj));
      form2.row(vj) += (m.corner_area(f, j) / m.point_area[vj]) * transform_form2(ch, sff);
    }
  }
  return form2;
}

// Diagonalise with one Jacobi rotation; order so |k1| ≥ |k2|.
void principal_directions(const Mesh& m, const RowMatrixX3f& form2, Curvature& c) {
  c.k1 = Eigen::VectorXf::Zero(m.num_vertices());
  c.k2 = Eigen::VectorXf::Zero(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) {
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
  }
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
// curvature.
void curvature_derivatives(const Mesh& m, const std::vector<FaceFrame>& frames, Curvature& c) {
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

}  // namespace

Curvature compute_curvature(const Mesh& m) {
  Curvature c;
  initial_frames(m, c);
  std::vector<FaceFrame> frames(static_cast<std::size_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) frames[static_cast<std::size_t>(f)] = face_frame(m, f);
  const RowMatrixX3f form2 = vertex_second_forms(m, c, frames);
  principal_directions(m, form2, c);
  curvature_derivatives(m, frames, c);
  c.feature_size = feature_size(c.k1, c.k2, m.radius);
  return c;
}

}  // namespace suiboku
