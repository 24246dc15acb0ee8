#include "core/depth_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace suiboku {

ProjectedVertices project_vertices(const Mesh& m, const Camera& camera) {
  ProjectedVertices pv;
  const int n = m.num_vertices();
  pv.camera.resize(static_cast<std::size_t>(n));
  pv.pixel.resize(static_cast<std::size_t>(n));
  const Eigen::Matrix3f R = camera.world_to_camera.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = camera.world_to_camera.topRightCorner<3, 1>().cast<float>();
  const float f = static_cast<float>(camera.focal_px);
  const Eigen::Vector2f pp = camera.principal_px.cast<float>();
  const bool perspective = camera.projection == Projection::Perspective;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f c = R * Eigen::Vector3f(m.V.row(i)) + t;
    pv.camera[static_cast<std::size_t>(i)] = c;
    const float s = perspective ? (c.z() > 0.0f ? f / c.z() : 0.0f) : f;
    pv.pixel[static_cast<std::size_t>(i)] = pp + s * c.head<2>();
  }
  return pv;
}

DepthBuffer rasterize_depth(const Mesh& m, const Camera& camera, const DepthOptions& options) {
  DepthBuffer db;
  db.width = camera.width;
  db.height = camera.height;
  const std::size_t npix = static_cast<std::size_t>(db.width) * static_cast<std::size_t>(db.height);
  db.depth.assign(npix, std::numeric_limits<float>::infinity());
  db.face.assign(npix, -1);
  db.face_offset.assign(static_cast<std::size_t>(m.num_faces()), 0.0f);

  const ProjectedVertices pv = project_vertices(m, camera);
  const bool perspective = camera.projection == Projection::Perspective;
  const float near = 1e-4f * m.radius;
  const float max_slope = options.max_slope_offset * m.radius;
  const float constant = options.constant_offset * m.radius;

  for (int f = 0; f < m.num_faces(); ++f) {
    const int i0 = m.F(f, 0), i1 = m.F(f, 1), i2 = m.F(f, 2);
    const Eigen::Vector3f& c0 = pv.camera[static_cast<std::size_t>(i0)];
    const Eigen::Vector3f& c1 = pv.camera[static_cast<std::size_t>(i1)];
    const Eigen::Vector3f& c2 = pv.camera[static_cast<std::size_t>(i2)];
    if (perspective && (c0.z() <= near || c1.z() <= near || c2.z() <= near)) continue;
    const Eigen::Vector2f& a = pv.pixel[static_cast<std::size_t>(i0)];
    const Eigen::Vector2f& b = pv.pixel[static_cast<std::size_t>(i1)];
    const Eigen::Vector2f& c = pv.pixel[static_cast<std::size_t>(i2)];
    const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (area == 0.0f || !std::isfinite(area)) continue;

    // Slope of camera z across the screen (plane through the projected corners).
    const float dzdx = ((c1.z() - c0.z()) * (c.y() - a.y()) - (c2.z() - c0.z()) * (b.y() - a.y())) / area;
    const float dzdy = ((c2.z() - c0.z()) * (b.x() - a.x()) - (c1.z() - c0.z()) * (c.x() - a.x())) / area;
    db.face_offset[static_cast<std::size_t>(f)] =
        std::min(options.slope_factor * std::max(std::abs(dzdx), std::abs(dzdy)), max_slope) + constant;

    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x(), b.x(), c.x()}) - 0.5f)));
    const int x1 = std::min(db.width - 1, static_cast<int>(std::floor(std::max({a.x(), b.x(), c.x()}) - 0.5f)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()}) - 0.5f)));
    const int y1 = std::min(db.height - 1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}) - 0.5f)));
    if (x0 > x1 || y0 > y1) continue;

    // Edge functions, scaled so the barycentrics are positive inside for either winding.
    const float inv = 1.0f / area;
    const float w0 = perspective ? 1.0f / c0.z() : c0.z();
    const float w1 = perspective ? 1.0f / c1.z() : c1.z();
    const float w2 = perspective ? 1.0f / c2.z() : c2.z();
    // Barycentric of corner 0 is the edge (b, c), etc.; each affine in (x, y).
    const float l0x = (b.y() - c.y()) * inv, l0y = (c.x() - b.x()) * inv;
    const float l1x = (c.y() - a.y()) * inv, l1y = (a.x() - c.x()) * inv;
    const float px0 = static_cast<float>(x0) + 0.5f, py0 = static_cast<float>(y0) + 0.5f;
    float l0_row = ((b.x() - px0) * (c.y() - py0) - (b.y() - py0) * (c.x() - px0)) * inv;
    float l1_row = ((c.x() - px0) * (a.y() - py0) - (c.y() - py0) * (a.x() - px0)) * inv;
    for (int y = y0; y <= y1; ++y) {
      float l0 = l0_row, l1 = l1_row;
      float* drow = db.depth.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(db.width);
      int* frow = db.face.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(db.width);
      for (int x = x0; x <= x1; ++x) {
        const float l2 = 1.0f - l0 - l1;
        if (l0 >= 0.0f && l1 >= 0.0f && l2 >= 0.0f) {
          const float w = l0 * w0 + l1 * w1 + l2 * w2;
          const float z = perspective ? 1.0f / w : w;
          if (z < drow[x]) {
            drow[x] = z;
            frow[x] = f;
          }
        }
        l0 += l0x;
        l1 += l1x;
      }
      l0_row += l0y;
      l1_row += l1y;
    }
  }
  return db;
}

}  // namespace suiboku
