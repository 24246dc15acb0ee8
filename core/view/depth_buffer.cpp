#include "core/view/depth_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/base/parallel.hpp"

namespace suiboku {

// The loops run over the cores from about a quarter of the bunny's faces: `paint` on the bunny is
// faster so on a free second core and no slower on a busy one (docs/benchmarks.md, "Parallel from
// a quarter of the bunny").
constexpr int kParallelFaces = 20'000;

ProjectedVertices project_vertices(const Mesh& m, const Camera& camera) {
  ProjectedVertices pv;
  project_vertices(m, camera, pv);
  return pv;
}

void project_vertices(const Mesh& m, const Camera& camera, ProjectedVertices& pv) {
  const int n = m.num_vertices();
  pv.camera.resize(static_cast<std::size_t>(n));
  pv.pixel.resize(static_cast<std::size_t>(n));
  const Eigen::Matrix3f R = camera.world_to_camera.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = camera.world_to_camera.topRightCorner<3, 1>().cast<float>();
  const float f = static_cast<float>(camera.focal_px);
  const Eigen::Vector2f pp = camera.principal_px.cast<float>();
  const bool perspective = camera.projection == Projection::Perspective;
  parallel_chunks(
      n, 16384,
      [&](int begin, int end, int) {
        for (int i = begin; i < end; ++i) {
          const Eigen::Vector3f c = R * Eigen::Vector3f(m.V.row(i)) + t;
          pv.camera[static_cast<std::size_t>(i)] = c;
          const float s = perspective ? (c.z() > 0.0f ? f / c.z() : 0.0f) : f;
          pv.pixel[static_cast<std::size_t>(i)] = pp + s * c.head<2>();
        }
      },
      kParallelFaces / 2);  // vertices
}

DepthBuffer rasterize_depth(const Mesh& mesh, const Camera& camera, const DepthOptions& options) {
  DepthBuffer db;
  rasterize_depth(mesh, camera, options, db);
  return db;
}

namespace {

// Scans one triangle (pixel positions a, b, c; nearness w0, w1, w2) into the buffer. Rows are
// cut to the covered run directly from the three edge crossings, so a row costs three
// multiply-adds whatever its length, and pixels outside the triangle are never visited.
void scan_triangle(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c,
                   float w0, float w1, float w2, float area, int f, int band_y0, int band_y1,
                   DepthBuffer& db) {
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x(), b.x(), c.x()}) - 0.5f)));
  const int x1 =
      std::min(db.width - 1, static_cast<int>(std::floor(std::max({a.x(), b.x(), c.x()}) - 0.5f)));
  const int y0 =
      std::max(band_y0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()}) - 0.5f)));
  const int y1 =
      std::min(band_y1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}) - 0.5f)));
  if (x0 > x1 || y0 > y1) return;
  // Barycentrics λ_k = c_k + lx_k·x + ly_k·y, scaled by 1/area (positive inside, either winding).
  const float inv = 1.0f / area;
  const float lx[3] = {(b.y() - c.y()) * inv, (c.y() - a.y()) * inv, (a.y() - b.y()) * inv};
  const float ly[3] = {(c.x() - b.x()) * inv, (a.x() - c.x()) * inv, (b.x() - a.x()) * inv};
  float lc[3] = {(b.x() * c.y() - b.y() * c.x()) * inv, (c.x() * a.y() - c.y() * a.x()) * inv,
                 0.0f};
  lc[2] = 1.0f - lc[0] - lc[1];
  const float wc = w2 + lc[0] * (w0 - w2) + lc[1] * (w1 - w2);
  const float wx = lx[0] * (w0 - w2) + lx[1] * (w1 - w2);
  const float wy = ly[0] * (w0 - w2) + ly[1] * (w1 - w2);
  // Edge k (opposite corner k) crossed at x = p.x + (y − p.y)·s, with its end points p, q in a
  // canonical order: the two triangles that share an edge then compute bit-identical crossings,
  // and a pixel centre on it belongs to both — never to neither (a pinhole in the surface).
  const Eigen::Vector2f* corner[3] = {&a, &b, &c};
  Eigen::Vector2f P[3];
  float S[3] = {0.0f, 0.0f, 0.0f};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2f* p = corner[(k + 1) % 3];
    const Eigen::Vector2f* q = corner[(k + 2) % 3];
    if (std::tie(q->y(), q->x()) < std::tie(p->y(), p->x())) std::swap(p, q);
    P[k] = *p;
    if (q->y() != p->y()) S[k] = (q->x() - p->x()) / (q->y() - p->y());
  }
  for (int y = y0; y <= y1; ++y) {
    const float py = static_cast<float>(y) + 0.5f;
    float lo = static_cast<float>(x0) + 0.5f, hi = static_cast<float>(x1) + 0.5f;  // pixel centres
    for (int k = 0; k < 3; ++k) {
      // A horizontal edge bounds only the rows, which y0..y1 and the other edges already do.
      if (lx[k] == 0.0f) continue;
      const float x = P[k].x() + (py - P[k].y()) * S[k];
      if (lx[k] > 0.0f)
        lo = std::max(lo, x);
      else
        hi = std::min(hi, x);
    }
    if (lo > hi) continue;
    const int first = static_cast<int>(std::ceil(lo - 0.5f)),
              last = static_cast<int>(std::floor(hi - 0.5f));
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(db.width);
    float* near_row = db.nearness.data() + row;
    int* face_row = db.face.data() + row;
    float w = wc + wx * (static_cast<float>(first) + 0.5f) + wy * py;
    for (int x = first; x <= last; ++x, w += wx) {
      const bool nearer = w > near_row[x];  // branch-free: the outcome is a coin toss
      near_row[x] = nearer ? w : near_row[x];
      face_row[x] = nearer ? f : face_row[x];
    }
  }
}

// Pass 1 for one face: its depth offset, and whether it is drawn (in front of the near plane,
// not a culled back face, not degenerate).
bool setup_face(const Mesh& m, const Eigen::Vector3f& eye, const Eigen::Vector3f& forward,
                const DepthOptions& options, int f, DepthBuffer& db) {
  const ProjectedVertices& pv = db.projected;
  const bool perspective = db.perspective;
  const int i0 = m.F(f, 0), i1 = m.F(f, 1), i2 = m.F(f, 2);
  const Eigen::Vector3f& c0 = pv.camera[static_cast<std::size_t>(i0)];
  const Eigen::Vector3f& c1 = pv.camera[static_cast<std::size_t>(i1)];
  const Eigen::Vector3f& c2 = pv.camera[static_cast<std::size_t>(i2)];
  const float near = 1e-4f * m.radius;
  if (perspective && (c0.z() <= near || c1.z() <= near || c2.z() <= near))
    return false;  // no clipping
  // On a closed, outward mesh a back face is always behind a front one.
  if (m.closed_outward) {
    const Eigen::Vector3f view = perspective ? Eigen::Vector3f(m.V.row(i0)) - eye : forward;
    if (Eigen::Vector3f(m.FN.row(f)).dot(view) >= 0.0f) return false;
  }
  const Eigen::Vector2f& a = pv.pixel[static_cast<std::size_t>(i0)];
  const Eigen::Vector2f& b = pv.pixel[static_cast<std::size_t>(i1)];
  const Eigen::Vector2f& c = pv.pixel[static_cast<std::size_t>(i2)];
  const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (area == 0.0f || !std::isfinite(area)) return false;
  // Slope of camera z across the screen (plane through the projected corners) → offset.
  const float dzdx =
      ((c1.z() - c0.z()) * (c.y() - a.y()) - (c2.z() - c0.z()) * (b.y() - a.y())) / area;
  const float dzdy =
      ((c2.z() - c0.z()) * (b.x() - a.x()) - (c1.z() - c0.z()) * (c.x() - a.x())) / area;
  db.face_offset[static_cast<std::size_t>(f)] =
      std::min(options.slope_factor * std::max(std::abs(dzdx), std::abs(dzdy)),
               options.max_slope_offset * m.radius) +
      options.constant_offset * m.radius;
  return true;
}

// Face f, drawn, scanned into rows [y0, y1] only.
void scan_face(const Mesh& m, int f, int y0, int y1, DepthBuffer& db) {
  const ProjectedVertices& pv = db.projected;
  const auto i0 = static_cast<std::size_t>(m.F(f, 0)), i1 = static_cast<std::size_t>(m.F(f, 1)),
             i2 = static_cast<std::size_t>(m.F(f, 2));
  const Eigen::Vector2f &a = pv.pixel[i0], &b = pv.pixel[i1], &c = pv.pixel[i2];
  if (std::max({a.y(), b.y(), c.y()}) < static_cast<float>(y0) ||
      std::min({a.y(), b.y(), c.y()}) > static_cast<float>(y1 + 1))
    return;  // wholly outside the rows (scan_triangle would find no row either)
  const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  const float z0 = pv.camera[i0].z(), z1 = pv.camera[i1].z(), z2 = pv.camera[i2].z();
  const bool perspective = db.perspective;
  const float w0 = perspective ? 1.0f / z0 : -z0;
  const float w1 = perspective ? 1.0f / z1 : -z1;
  const float w2 = perspective ? 1.0f / z2 : -z2;
  scan_triangle(a, b, c, w0, w1, w2, area, f, y0, y1, db);
}

}  // namespace

// Two passes over the cores: faces in chunks (offsets, culling), then the image in bands of rows,
// each band scanning every face in face order: each pixel sees the faces in the serial order, so
// the buffer is the serial pass's, whatever the number of threads.
void rasterize_depth(const Mesh& m, const Camera& camera, const DepthOptions& options,
                     DepthBuffer& db) {
  db.width = camera.width;
  db.height = camera.height;
  const std::size_t npix = static_cast<std::size_t>(db.width) * static_cast<std::size_t>(db.height);
  db.perspective = camera.projection == Projection::Perspective;
  db.nearness.assign(npix, db.perspective ? 0.0f : -std::numeric_limits<float>::infinity());
  db.face.assign(npix, -1);
  const int nf = m.num_faces();
  db.face_offset.assign(static_cast<std::size_t>(nf), 0.0f);
  project_vertices(m, camera, db.projected);
  const Eigen::Vector3f eye = camera.eye().cast<float>(), forward = camera.forward().cast<float>();
  if (nf < kParallelFaces || cv::getNumThreads() <= 1) {  // one pass over the faces
    for (int f = 0; f < nf; ++f)
      if (setup_face(m, eye, forward, options, f, db)) scan_face(m, f, 0, db.height - 1, db);
    return;
  }
  db.face_drawn.resize(static_cast<std::size_t>(nf));
  parallel_chunks(nf, 16384, [&](int begin, int end, int) {
    for (int f = begin; f < end; ++f)
      db.face_drawn[static_cast<std::size_t>(f)] =
          setup_face(m, eye, forward, options, f, db) ? 1 : 0;
  });
  // Bands of rows, each scanning every drawn face in face order.
  const int bands = std::clamp(cv::getNumThreads(), 1, std::max(1, db.height));
  const int rows = (db.height + bands - 1) / std::max(1, bands);
  parallel_chunks(db.height, std::max(1, rows), [&](int y0, int y1, int) {
    for (int f = 0; f < nf; ++f)
      if (db.face_drawn[static_cast<std::size_t>(f)]) scan_face(m, f, y0, y1 - 1, db);
  });
}

}  // namespace suiboku
