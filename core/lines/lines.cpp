#include "core/lines/lines.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/parallel.hpp"
#include "core/lines/line_chaining.hpp"

namespace suiboku {
namespace {

using Vec3 = Eigen::Vector3f;

// One face's crossing of a scalar field on the edge between corners, computed from the lower
// vertex id to the higher so that both faces of an edge produce the very same point.
struct Crossing {
  Vec3 p;
  float s;  // parameter from the lower-id vertex
  int lo, hi;
};
Crossing cross_edge(const Mesh& m, int a, int b, float fa, float fb) {
  if (a > b) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  const float s = fa / (fa - fb);
  return {Vec3(m.V.row(a)) + s * (Vec3(m.V.row(b)) - Vec3(m.V.row(a))), s, a, b};
}
float lerp_at(const Crossing& c, const std::vector<float>& f) {
  return f[static_cast<std::size_t>(c.lo)] +
         c.s * (f[static_cast<std::size_t>(c.hi)] - f[static_cast<std::size_t>(c.lo)]);
}

// Emits the pieces of segment (p0, p1) where num/den > 0 (num, den linear along it). Cut ends get
// no key; alpha is x/(x+fade) with x = num/den, or 1 when fade ≤ 0.
void emit_trimmed(const Vec3& p0, const Vec3& p1, int key0, int key1, float n0, float n1, float d0,
                  float d1, float fade, std::vector<LineSegment>& out) {
  float cuts[4] = {0.0f, 1.0f, 1.0f, 1.0f};
  int nc = 1;
  if ((n0 > 0.0f) != (n1 > 0.0f) && n0 != n1) cuts[nc++] = n0 / (n0 - n1);
  if ((d0 > 0.0f) != (d1 > 0.0f) && d0 != d1) cuts[nc++] = d0 / (d0 - d1);
  cuts[nc++] = 1.0f;
  std::sort(cuts, cuts + nc);
  const auto alpha = [&](float t) {
    if (fade <= 0.0f) return 1.0f;
    const float n = n0 + t * (n1 - n0), d = d0 + t * (d1 - d0);
    const float x = d != 0.0f ? std::max(n / d, 0.0f) : 0.0f;
    return x / (x + fade);
  };
  for (int i = 0; i + 1 < nc; ++i) {
    const float a = cuts[i], b = cuts[i + 1];
    if (b - a <= 0.0f) continue;
    const float mid = 0.5f * (a + b);
    const float n = n0 + mid * (n1 - n0), d = d0 + mid * (d1 - d0);
    if (!(n * d > 0.0f)) continue;
    LineSegment seg;
    seg.p[0] = p0 + a * (p1 - p0);
    seg.p[1] = p0 + b * (p1 - p0);
    seg.key[0] = a == 0.0f ? key0 : -1;
    seg.key[1] = b == 1.0f ? key1 : -1;
    seg.strength[0] = alpha(a);
    seg.strength[1] = alpha(b);
    out.push_back(seg);
  }
}

// Zero set of `field` in face f, trimmed by num/den > 0 (a null num or den counts as 1).
void isoline_in_face(const Mesh& m, int f, const std::vector<float>& field,
                     const std::vector<float>* num, const std::vector<float>* den, float fade,
                     std::vector<LineSegment>& out) {
  const int v[3] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
  const float fv[3] = {field[static_cast<std::size_t>(v[0])], field[static_cast<std::size_t>(v[1])],
                       field[static_cast<std::size_t>(v[2])]};
  const bool neg[3] = {fv[0] < 0.0f, fv[1] < 0.0f, fv[2] < 0.0f};
  if (neg[0] == neg[1] && neg[1] == neg[2]) return;
  // The corner whose sign differs from the other two.
  const int k = neg[0] == neg[1] ? 2 : (neg[0] == neg[2] ? 1 : 0);
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const Crossing c0 = cross_edge(m, v[k], v[k1], fv[k], fv[k1]);
  const Crossing c1 = cross_edge(m, v[k], v[k2], fv[k], fv[k2]);
  const float n0 = num ? lerp_at(c0, *num) : 1.0f, n1 = num ? lerp_at(c1, *num) : 1.0f;
  const float d0 = den ? lerp_at(c0, *den) : 1.0f, d1 = den ? lerp_at(c1, *den) : 1.0f;
  emit_trimmed(c0.p, c1.p, m.FE(f, k), m.FE(f, k2), n0, n1, d0, d1, fade, out);
}

// Face f's corners as the apparent-ridge test sees them.
struct RidgeFace {
  int v[3];
  float q[3];    // q1
  float D[3];    // derivative of q1 along t1, with t1 made consistent with corner 0's t1
  Vec3 grad[3];  // sign-free: the direction q1 grows in
  Vec3 normal;
};

RidgeFace ridge_face(const Mesh& m, const ViewFields& vf, int f) {
  RidgeFace r;
  for (int i = 0; i < 3; ++i) r.v[i] = m.F(f, i);
  const Vec3& t0 = vf.t1[static_cast<std::size_t>(r.v[0])];
  for (int i = 0; i < 3; ++i) {
    const Vec3& ti = vf.t1[static_cast<std::size_t>(r.v[i])];
    const float d = vf.dt1q1[static_cast<std::size_t>(r.v[i])];
    r.q[i] = vf.q1[static_cast<std::size_t>(r.v[i])];
    r.D[i] = ti.dot(t0) < 0.0f ? -d : d;
    r.grad[i] = d * ti;
  }
  r.normal = m.FN.row(f);
  return r;
}

// An end of a ridge segment: its point, q1 there and its chaining key.
struct RidgeEnd {
  Vec3 p;
  float q;
  int key;
};

// Where D changes sign along the face's edges, each interpolated from the lower vertex id so
// that both faces of an edge produce the very same point; returns how many there are.
int ridge_crossings(const Mesh& m, int f, const RidgeFace& r, RidgeEnd (&ends)[3]) {
  int nz = 0;
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;  // edge e runs from corner e to e+1: FE(f, e)
    if (r.D[i] * r.D[j] > 0.0f || (r.D[i] == 0.0f && r.D[j] == 0.0f)) continue;
    int a = i, b = j;
    if (r.v[a] > r.v[b]) std::swap(a, b);
    const float s = std::abs(r.D[a]) / (std::abs(r.D[a]) + std::abs(r.D[b]));
    ends[nz].p = Vec3(m.V.row(r.v[a])) + s * (Vec3(m.V.row(r.v[b])) - Vec3(m.V.row(r.v[a])));
    ends[nz].q = r.q[a] + s * (r.q[b] - r.q[a]);
    ends[nz].key = m.FE(f, e);
    ++nz;
  }
  return nz;
}

// Emits segment (a, b) where q1 is above thresh at either end and a maximum across it.
void emit_ridge_segment(const Mesh& m, const RidgeFace& r, const RidgeEnd& a, const RidgeEnd& b,
                        float thresh, bool fade, std::vector<LineSegment>& out) {
  const float ka_str = a.q - thresh, kb_str = b.q - thresh;
  if (ka_str <= 0.0f && kb_str <= 0.0f) return;
  // Maximum test: the gradients on each side of the segment point towards it.
  const Vec3 perp = r.normal.cross(b.p - a.p);
  Vec3 pos = Vec3::Zero(), negs = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const float side = (Vec3(m.V.row(r.v[i])) - a.p).dot(perp);
    (side > 0.0f ? pos : negs) += r.grad[i];
  }
  if (pos.dot(perp) > 0.0f || negs.dot(perp) < 0.0f) return;
  LineSegment seg;
  seg.p[0] = a.p;
  seg.p[1] = b.p;
  seg.key[0] = a.key;
  seg.key[1] = b.key;
  const auto alpha = [&](float k) {
    k = std::max(k, 0.0f);
    return fade ? k / (k + thresh) : (k > 0.0f ? 1.0f : 0.0f);
  };
  seg.strength[0] = alpha(ka_str);
  seg.strength[1] = alpha(kb_str);
  out.push_back(seg);
}

// Apparent ridge in face f (Judd et al. 2007): where the derivative of q1 along t1 changes sign,
// q1 is above the threshold, and q1 is a maximum across the segment.
void apparent_ridge_in_face(const Mesh& m, const ViewFields& vf, int f, float thresh, bool fade,
                            float min_ndotv, std::vector<LineSegment>& out) {
  const int v[3] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
  const auto q = [&](int i) { return vf.q1[static_cast<std::size_t>(v[i])]; };
  if (q(0) <= thresh && q(1) <= thresh && q(2) <= thresh) return;
  for (int i : v)
    if (std::abs(vf.ndotv[static_cast<std::size_t>(i)]) < min_ndotv) return;
  const RidgeFace r = ridge_face(m, vf, f);
  RidgeEnd ends[3];
  const int nz = ridge_crossings(m, f, r, ends);
  if (nz < 2) return;
  if (nz == 2) {
    emit_ridge_segment(m, r, ends[0], ends[1], thresh, fade, out);
  } else {
    // Three crossings: a Y through the centroid, whose key no edge shares.
    const Vec3 centroid = (Vec3(m.V.row(v[0])) + Vec3(m.V.row(v[1])) + Vec3(m.V.row(v[2]))) / 3.0f;
    const RidgeEnd centre{centroid, (q(0) + q(1) + q(2)) / 3.0f, m.num_edges() + f};
    for (const RidgeEnd& end : ends) emit_ridge_segment(m, r, end, centre, thresh, fade, out);
  }
}

// Faces with a vertex on one of `edges`: there the surface is not smooth, so n·v, curvature
// and their lines mean nothing; the crease itself is the line.
// A right-angled edge averages its vertex normals 45° away from each face, a cube corner 55°.
constexpr float kMaxCornerDeviationDeg = 40.0f;

void faces_touching_edges(const Mesh& m, const std::vector<int>& edges, float max_deviation_deg,
                          std::vector<char>& vertex, std::vector<char>& face) {
  face.assign(static_cast<std::size_t>(m.num_faces()), 0);
  if (edges.empty()) return;
  vertex.assign(static_cast<std::size_t>(m.num_vertices()), 0);
  for (int e : edges)
    vertex[static_cast<std::size_t>(m.E(e, 0))] = vertex[static_cast<std::size_t>(m.E(e, 1))] = 1;
  // A crease corner spoils a face only where its averaged normal is far from the face's own: that
  // is what makes false contours (a cube's corner normal is 55° off every face). Irregular scans
  // have many sharp edges whose vertex normals still fit their faces; their lines stay.
  const float cos_limit = std::cos(max_deviation_deg * std::numbers::pi_v<float> / 180.0f);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = m.F(f, k);
      if (vertex[static_cast<std::size_t>(v)] &&
          Vec3(m.N.row(v)).dot(Vec3(m.FN.row(f))) < cos_limit)
        face[static_cast<std::size_t>(f)] = 1;
    }
}

void crease_edges(const Mesh& m, float crease_angle_deg, std::vector<int>& creases) {
  const float cos_limit = std::cos(crease_angle_deg * std::numbers::pi_v<float> / 180.0f);
  creases.clear();
  for (int e = 0; e < m.num_edges(); ++e) {
    const int f0 = m.EF(e, 0), f1 = m.EF(e, 1);
    if (f1 >= 0 && Vec3(m.FN.row(f0)).dot(Vec3(m.FN.row(f1))) < cos_limit) creases.push_back(e);
  }
}

void edge_segments(const Mesh& m, const std::vector<int>& edges, std::vector<LineSegment>& out) {
  for (int e : edges) {
    LineSegment seg;
    seg.p[0] = m.V.row(m.E(e, 0));
    seg.p[1] = m.V.row(m.E(e, 1));
    seg.key[0] = m.E(e, 0);
    seg.key[1] = m.E(e, 1);
    out.push_back(seg);
  }
}

// Occluding contours where the smooth rule cannot run (faces next to a crease corner): the mesh
// edges between a face that looks at the eye and one that looks away, by the faces' own normals,
// so a coarse or faceted mesh keeps its whole outline. Edges that are creases are left to the
// crease lines when those are drawn. Keys are vertex ids after `key_base`, a range of their own.
void faceted_contour_edges(const Mesh& m, const Camera& camera,
                           const std::vector<char>& near_crease, const std::vector<char>* is_crease,
                           int key_base, std::vector<LineSegment>& out) {
  const bool perspective = camera.projection == Projection::Perspective;
  const Vec3 eye = camera.eye().cast<float>(), axis = (-camera.forward()).cast<float>();
  const auto facing = [&](int f) {
    const Vec3 c =
        (Vec3(m.V.row(m.F(f, 0))) + Vec3(m.V.row(m.F(f, 1))) + Vec3(m.V.row(m.F(f, 2)))) / 3.0f;
    return Vec3(m.FN.row(f)).dot(perspective ? Vec3(eye - c) : axis) > 0.0f;
  };
  for (int e = 0; e < m.num_edges(); ++e) {
    const int f0 = m.EF(e, 0), f1 = m.EF(e, 1);
    if (f1 < 0 ||
        !(near_crease[static_cast<std::size_t>(f0)] || near_crease[static_cast<std::size_t>(f1)]))
      continue;
    if (is_crease && (*is_crease)[static_cast<std::size_t>(e)]) continue;
    if (facing(f0) == facing(f1)) continue;
    LineSegment seg;
    seg.p[0] = m.V.row(m.E(e, 0));
    seg.p[1] = m.V.row(m.E(e, 1));
    seg.key[0] = key_base + m.E(e, 0);
    seg.key[1] = key_base + m.E(e, 1);
    out.push_back(seg);
  }
}

// The view-dependent fields of one vertex: n·v, κr, the SC numerator and, for ARs, q1 and t1.
void vertex_view_fields(const Mesh& m, const Curvature& c, int i, const Vec3& view, float sc_thresh,
                        bool want_sc, bool want_ar, ViewFields& vf) {
  const auto si = static_cast<std::size_t>(i);
  const Vec3 n = m.N.row(i);
  const float ndotv = n.dot(view);
  const float u = view.dot(Vec3(c.e1.row(i))), up = view.dot(Vec3(c.e2.row(i)));
  const float u2 = u * u, up2 = up * up;
  const float k1 = c.k1[i], k2 = c.k2[i];
  vf.ndotv[si] = ndotv;
  vf.kr[si] = k1 * u2 + k2 * up2;
  const float sin2 = u2 + up2;
  const float inv_sin2 = sin2 > 1e-12f ? 1.0f / sin2 : 0.0f;
  if (want_sc) {
    if (sin2 > 1e-12f) {
      const float d = c.dcurv(i, 0), e = c.dcurv(i, 1), g = c.dcurv(i, 2), h = c.dcurv(i, 3);
      const float dwkr = (u2 * (u * d + 3.0f * up * e) + up2 * (3.0f * u * g + up * h)) * inv_sin2;
      const float tr = (k2 - k1) * u * up * inv_sin2;
      vf.sc_num[si] = dwkr - 2.0f * ndotv * tr * tr - sc_thresh * ndotv;
    } else {
      vf.sc_num[si] = -sc_thresh * ndotv;  // facing the eye: no radial direction, no SC
    }
  }
  if (want_ar) {
    const float sec = 1.0f / std::max(std::abs(ndotv), 1e-4f);
    float uh = 1.0f, uph = 0.0f;
    if (sin2 > 1e-12f) {
      const float inv = std::sqrt(inv_sin2);
      uh = u * inv;
      uph = up * inv;
    }
    const float s1 = sec - 1.0f;
    const float Q11 = k1 * (1.0f + s1 * uh * uh), Q12 = k1 * s1 * uh * uph;
    const float Q21 = k2 * s1 * uh * uph, Q22 = k2 * (1.0f + s1 * uph * uph);
    const float m11 = Q11 * Q11 + Q21 * Q21, m12 = Q11 * Q12 + Q21 * Q22;
    const float m22 = Q12 * Q12 + Q22 * Q22;
    const float mean = 0.5f * (m11 + m22);
    const float lambda = mean + std::sqrt(m12 * m12 + 0.25f * (m22 - m11) * (m22 - m11));
    // Eigenvector of QᵀQ for lambda, from whichever row gives the longer solution.
    float a = m12, b = lambda - m11;
    const float a2 = lambda - m22, b2 = m12;
    if (a2 * a2 + b2 * b2 > a * a + b * b) a = a2, b = b2;
    if (a * a + b * b == 0.0f) a = 1.0f, b = 0.0f;  // isotropic: any direction
    const float inv_len = 1.0f / std::sqrt(a * a + b * b);
    vf.q1[si] = lambda;
    vf.t1[si] = (a * inv_len) * Vec3(c.e1.row(i)) + (b * inv_len) * Vec3(c.e2.row(i));
  }
}

// Vertices where Dt1q1 is needed: the corners of faces that reach the AR threshold, i.e. those
// with a face around them where the vertex or one of the face's other two corners does.
void mark_ar_vertices(const Mesh& m, float ar_thresh, int begin, int end, ViewFields& vf) {
  for (int v = begin; v < end; ++v) {
    const auto sv = static_cast<std::size_t>(v);
    bool needed = vf.q1[sv] > ar_thresh;
    for (int o = m.vertex_face_offsets[sv]; o < m.vertex_face_offsets[sv + 1] && !needed; ++o) {
      const Eigen::Vector2i& ab = m.vertex_face_opposite[static_cast<std::size_t>(o)];
      needed = vf.q1[static_cast<std::size_t>(ab[0])] > ar_thresh ||
               vf.q1[static_cast<std::size_t>(ab[1])] > ar_thresh;
    }
    vf.needed[sv] = needed ? 1 : 0;
  }
}

void mark_ar_vertices_by_face(const Mesh& m, float ar_thresh, ViewFields& vf) {
  std::fill(vf.needed.begin(), vf.needed.end(), 0);
  for (int f = 0; f < m.num_faces(); ++f) {
    const auto a = static_cast<std::size_t>(m.F(f, 0)), b = static_cast<std::size_t>(m.F(f, 1)),
               d = static_cast<std::size_t>(m.F(f, 2));
    if (vf.q1[a] > ar_thresh || vf.q1[b] > ar_thresh || vf.q1[d] > ar_thresh)
      vf.needed[a] = vf.needed[b] = vf.needed[d] = 1;
  }
}

void compute_dt1q1(const Mesh& m, int begin, int end, ViewFields& vf) {
  const std::vector<char>& needed = vf.needed;
  // Dt1q1: difference quotient towards the point straight along ±t1 on each face's opposite
  // edge, with the distance foreshortened by |cos θ|; the first two estimates are averaged.
  for (int i = begin; i < end; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (!needed[si]) continue;
    const Vec3 p = m.V.row(i);
    const Vec3 t1 = vf.t1[si];
    const Vec3 t2 = Vec3(m.N.row(i)).cross(t1);
    const float scale = std::max(std::abs(vf.ndotv[si]), 1e-4f);
    float sum = 0.0f;
    int count = 0;
    for (int o = m.vertex_face_offsets[si]; o < m.vertex_face_offsets[si + 1] && count < 2; ++o) {
      const int a = m.vertex_face_opposite[static_cast<std::size_t>(o)][0];
      const int b = m.vertex_face_opposite[static_cast<std::size_t>(o)][1];
      const Vec3 pa = m.V.row(a), pb = m.V.row(b);
      const float da = (pa - p).dot(t2), db = (pb - p).dot(t2);
      if ((da > 0.0f && db > 0.0f) || (da < 0.0f && db < 0.0f) || da == db) continue;
      const float s = da / (da - db);
      const Vec3 x = pa + s * (pb - pa);
      const float dist = (x - p).dot(t1) * scale;
      if (std::abs(dist) < 1e-12f) continue;
      const float qx =
          vf.q1[static_cast<std::size_t>(a)] +
          s * (vf.q1[static_cast<std::size_t>(b)] - vf.q1[static_cast<std::size_t>(a)]);
      sum += (qx - vf.q1[si]) / dist;
      ++count;
    }
    vf.dt1q1[si] = count > 0 ? sum / static_cast<float>(count) : 0.0f;
  }
}

// One pass over the smooth faces for the three surface line types, while each face's data is hot.
void surface_line_segments(const Mesh& m, const ViewFields& vf,
                           const std::vector<char>& near_crease, const LineOptions& options,
                           float fs2, int begin, int end, std::vector<LineSegment>& oc,
                           std::vector<LineSegment>& sc, std::vector<LineSegment>& ar) {
  const bool want_oc = options.types.has(LineType::Contour);
  const bool want_sc = options.types.has(LineType::Suggestive);
  const bool want_ar = options.types.has(LineType::ApparentRidge);
  const float sc_fade = options.fade ? options.sc_fade / fs2 : 0.0f;
  const float ar_thresh = options.ar_threshold / fs2;
  const std::vector<float>* oc_trim = options.trim_contours ? &vf.kr : nullptr;
  for (int f = begin; f < end; ++f) {
    if (near_crease[static_cast<std::size_t>(f)]) continue;
    if (want_oc) isoline_in_face(m, f, vf.ndotv, oc_trim, nullptr, 0.0f, oc);
    if (want_sc) {
      const auto v0 = static_cast<std::size_t>(m.F(f, 0)), v1 = static_cast<std::size_t>(m.F(f, 1)),
                 v2 = static_cast<std::size_t>(m.F(f, 2));
      const float d[3] = {vf.ndotv[v0], vf.ndotv[v1], vf.ndotv[v2]};
      const float n[3] = {vf.sc_num[v0], vf.sc_num[v1], vf.sc_num[v2]};
      const bool back = d[0] <= 0.0f && d[1] <= 0.0f && d[2] <= 0.0f;  // wholly back-facing
      const bool fails = n[0] <= 0.0f && n[1] <= 0.0f && n[2] <= 0.0f && d[0] >= 0.0f &&
                         d[1] >= 0.0f && d[2] >= 0.0f;  // the test fails on the whole face
      if (!back && !fails) isoline_in_face(m, f, vf.kr, &vf.sc_num, &vf.ndotv, sc_fade, sc);
    }
    if (want_ar)
      apparent_ridge_in_face(m, vf, f, ar_thresh, options.fade, options.ar_min_ndotv, ar);
  }
}

// Chunk sizes of the parallel loops (big enough that a chunk costs far more than handing it to a
// thread), and the sizes from which they run in parallel: about a quarter of the bunny's
// (docs/benchmarks.md, "Parallel from a quarter of the bunny").
constexpr int kVertexGrain = 8192;
constexpr int kFaceGrain = 16384;
constexpr int kParallelVertices = 10'000;
constexpr int kParallelFaces = 20'000;

// The OC, SC and AR segments of all smooth faces, face chunks over the cores, joined in chunk
// order: the same segments in the same order as one serial pass.
void surface_lines_parallel(const Mesh& m, const ViewFields& vf,
                            const std::vector<char>& near_crease, const LineOptions& options,
                            float fs2, LineWorkspace& ws) {
  if (m.num_faces() < kParallelFaces || cv::getNumThreads() <= 1) {  // one pass, no copies
    surface_line_segments(m, vf, near_crease, options, fs2, 0, m.num_faces(), ws.segments[0],
                          ws.segments[1], ws.segments[2]);
    return;
  }
  const int chunks = chunk_count(m.num_faces(), kFaceGrain);
  if (ws.chunk_segments.size() < static_cast<std::size_t>(chunks))
    ws.chunk_segments.resize(static_cast<std::size_t>(chunks));
  parallel_chunks(
      m.num_faces(), kFaceGrain,
      [&](int begin, int end, int chunk) {
        auto& out = ws.chunk_segments[static_cast<std::size_t>(chunk)];
        for (auto& v : out) v.clear();
        surface_line_segments(m, vf, near_crease, options, fs2, begin, end, out[0], out[1], out[2]);
      },
      kParallelFaces);
  for (int t = 0; t < 3; ++t) {
    std::vector<LineSegment>& joined = ws.segments[static_cast<std::size_t>(t)];
    joined.clear();
    for (int c = 0; c < chunks; ++c) {
      const auto& part =
          ws.chunk_segments[static_cast<std::size_t>(c)][static_cast<std::size_t>(t)];
      joined.insert(joined.end(), part.begin(), part.end());
    }
  }
}

}  // namespace

void compute_view_fields(const Mesh& m, const Curvature& c, const Camera& camera,
                         const LineOptions& options, ViewFields& vf) {
  const int nv = m.num_vertices();
  const float fs2 = c.feature_size * c.feature_size;
  const float sc_thresh = options.sc_threshold / fs2;
  const bool want_sc = options.types.has(LineType::Suggestive);
  const bool want_ar = options.types.has(LineType::ApparentRidge);
  const bool perspective = camera.projection == Projection::Perspective;
  const Vec3 eye = camera.eye().cast<float>();
  const Vec3 axis = (-camera.forward()).cast<float>();

  vf.ndotv.resize(static_cast<std::size_t>(nv));
  vf.kr.resize(static_cast<std::size_t>(nv));
  if (want_sc) vf.sc_num.resize(static_cast<std::size_t>(nv));
  if (want_ar) {
    vf.q1.resize(static_cast<std::size_t>(nv));
    vf.t1.resize(static_cast<std::size_t>(nv));
    vf.dt1q1.assign(static_cast<std::size_t>(nv), 0.0f);
  }
  // Per vertex, so over the cores; each pass needs the whole of the one before.
  parallel_chunks(
      nv, kVertexGrain,
      [&](int begin, int end, int) {
        for (int i = begin; i < end; ++i) {
          const Vec3 view = perspective ? Vec3(eye - Vec3(m.V.row(i))).normalized() : axis;
          vertex_view_fields(m, c, i, view, sc_thresh, want_sc, want_ar, vf);
        }
      },
      kParallelVertices);
  if (want_ar) {
    vf.needed.resize(static_cast<std::size_t>(nv));
    const float ar_thresh = options.ar_threshold / fs2;
    if (nv < kParallelVertices || cv::getNumThreads() <= 1)
      mark_ar_vertices_by_face(m, ar_thresh, vf);  // the same marks, fewer reads
    else
      parallel_chunks(nv, kVertexGrain, [&](int begin, int end, int) {
        mark_ar_vertices(m, ar_thresh, begin, end, vf);
      });
    parallel_chunks(
        nv, kVertexGrain, [&](int begin, int end, int) { compute_dt1q1(m, begin, end, vf); },
        kParallelVertices);
  }
}

ViewFields compute_view_fields(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                               const LineOptions& options) {
  ViewFields vf;
  compute_view_fields(mesh, curv, camera, options, vf);
  return vf;
}

LineSet extract_lines(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                      const LineOptions& options) {
  LineWorkspace ws;
  return extract_lines(mesh, curv, camera, options, ws);
}

LineSet extract_lines(const Mesh& m, const Curvature& c, const Camera& camera,
                      const LineOptions& options, LineWorkspace& ws) {
  compute_view_fields(m, c, camera, options, ws.fields);
  const ViewFields& vf = ws.fields;
  const float fs2 = c.feature_size * c.feature_size;
  const int nf = m.num_faces();
  // Creases depend on the mesh and the angle only: kept in the workspace across views.
  if (ws.crease_angle_deg != options.crease_angle_deg ||
      ws.near_crease.size() != static_cast<std::size_t>(nf)) {
    crease_edges(m, options.crease_angle_deg, ws.creases);
    faces_touching_edges(m, ws.creases, kMaxCornerDeviationDeg, ws.vertex_marks, ws.near_crease);
    ws.crease_angle_deg = options.crease_angle_deg;
  }
  const std::vector<int>& creases = ws.creases;
  const std::vector<char>& near_crease = ws.near_crease;
  // Edge keys (and face centres after them) for the interpolated lines, then vertex keys for
  // the faceted contours.
  const int key_count = m.num_edges() + nf + m.num_vertices();
  std::vector<int>& workspace = ws.keys;
  LineSet out;

  const bool want_oc = options.types.has(LineType::Contour);
  const bool want_sc = options.types.has(LineType::Suggestive);
  const bool want_ar = options.types.has(LineType::ApparentRidge);
  std::vector<LineSegment>& oc = ws.segments[0];
  std::vector<LineSegment>& sc = ws.segments[1];
  std::vector<LineSegment>& ar = ws.segments[2];
  oc.clear();
  sc.clear();
  ar.clear();
  if (want_oc || want_sc || want_ar) surface_lines_parallel(m, vf, near_crease, options, fs2, ws);
  if (want_oc) {
    std::vector<char>& is_crease = ws.crease_marks;
    const bool draw_creases = options.types.has(LineType::Crease);
    if (draw_creases) {
      is_crease.assign(static_cast<std::size_t>(m.num_edges()), 0);
      for (int e : creases) is_crease[static_cast<std::size_t>(e)] = 1;
    }
    faceted_contour_edges(m, camera, near_crease, draw_creases ? &is_crease : nullptr,
                          m.num_edges() + nf, oc);
    chain_segments(oc, LineType::Contour, key_count, workspace, out.polylines);
  }
  if (want_sc) chain_segments(sc, LineType::Suggestive, key_count, workspace, out.polylines);
  if (want_ar) chain_segments(ar, LineType::ApparentRidge, key_count, workspace, out.polylines);

  std::vector<LineSegment>& segments = ws.segments[0];
  if (options.types.has(LineType::Boundary)) {
    segments.clear();
    edge_segments(m, m.boundary_edges, segments);
    chain_segments(segments, LineType::Boundary, key_count, workspace, out.polylines);
  }
  if (options.types.has(LineType::Crease)) {
    segments.clear();
    edge_segments(m, creases, segments);
    chain_segments(segments, LineType::Crease, key_count, workspace, out.polylines);
  }
  project_lines(out, camera);
  return out;
}

std::vector<int> crease_edges(const Mesh& mesh, float crease_angle_deg) {
  std::vector<int> creases;
  crease_edges(mesh, crease_angle_deg, creases);
  return creases;
}

void project_lines(LineSet& lines, const Camera& camera) {
  const int n = static_cast<int>(lines.polylines.size());
  parallel_chunks(
      n, 256,
      [&](int begin, int end, int) {
        for (int k = begin; k < end; ++k) {
          Polyline& line = lines.polylines[static_cast<std::size_t>(k)];
          line.image.resize(line.points.size());
          for (std::size_t i = 0; i < line.points.size(); ++i)
            line.image[i] = camera.project(line.points[i].cast<double>()).cast<float>();
        }
      },
      2000);  // polylines; the bunny's view has about 800
}

}  // namespace suiboku

namespace suiboku {

std::string_view line_type_name(LineType type) {
  switch (type) {
    case LineType::Contour:
      return "oc";
    case LineType::Suggestive:
      return "sc";
    case LineType::ApparentRidge:
      return "ar";
    case LineType::Boundary:
      return "boundary";
    case LineType::Crease:
      return "crease";
  }
  return "?";
}

std::optional<LineType> parse_line_type(std::string_view name) {
  for (int t = 0; t < kLineTypeCount; ++t)
    if (line_type_name(static_cast<LineType>(t)) == name) return static_cast<LineType>(t);
  return std::nullopt;
}

}  // namespace suiboku
