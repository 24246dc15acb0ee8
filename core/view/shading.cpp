#include "core/view/shading.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace suiboku {

namespace {

cv::Mat shade(const Mesh& m, const Camera& camera, const DepthBuffer& depth,
              const ShadingOptions& options) {
  cv::Mat image(depth.height, depth.width, CV_8UC1,
                cv::Scalar(std::lround(255.0f * options.background)));
  const ProjectedVertices pv = project_vertices(m, camera);
  const Eigen::Matrix3f R = camera.world_to_camera.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f light = options.light_dir.normalized();
  const bool perspective = camera.projection == Projection::Perspective;
  for (int y = 0; y < depth.height; ++y) {
    unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = 0; x < depth.width; ++x) {
      const int f = depth.face[static_cast<std::size_t>(depth.index(x, y))];
      if (f < 0) continue;
      const Eigen::Vector2f p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const int v[3] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
      const Eigen::Vector2f& a = pv.pixel[static_cast<std::size_t>(v[0])];
      const Eigen::Vector2f& b = pv.pixel[static_cast<std::size_t>(v[1])];
      const Eigen::Vector2f& c = pv.pixel[static_cast<std::size_t>(v[2])];
      const float area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      float l[3] = {((b.x() - p.x()) * (c.y() - p.y()) - (b.y() - p.y()) * (c.x() - p.x())) / area,
                    ((c.x() - p.x()) * (a.y() - p.y()) - (c.y() - p.y()) * (a.x() - p.x())) / area,
                    0.0f};
      l[2] = 1.0f - l[0] - l[1];
      if (perspective) {  // perspective-correct weights
        float sum = 0.0f;
        for (int k = 0; k < 3; ++k) sum += l[k] /= pv.camera[static_cast<std::size_t>(v[k])].z();
        for (float& w : l) w /= sum;
      }
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      for (int k = 0; k < 3; ++k) n += l[k] * Eigen::Vector3f(m.N.row(v[k]));
      n = R * n.normalized();
      // Two-sided: a surface seen from behind is lit as if it faced the eye.
      const Eigen::Vector3f to_eye =
          perspective ? Eigen::Vector3f(-(pv.camera[static_cast<std::size_t>(v[0])]).normalized())
                      : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
      if (n.dot(to_eye) < 0.0f) n = -n;
      const float shade = options.ambient + (1.0f - options.ambient) * std::max(0.0f, n.dot(light));
      row[x] = static_cast<unsigned char>(std::lround(255.0f * std::clamp(shade, 0.0f, 1.0f)));
    }
  }
  return image;
}

}  // namespace

Camera scaled_camera(const Camera& camera, int factor) {
  Camera c = camera;
  c.width *= factor;
  c.height *= factor;
  c.focal_px *= factor;
  c.principal_px *= factor;
  return c;
}

cv::Mat render_shaded(const Mesh& mesh, const Camera& camera, const ShadingOptions& options) {
  const int s = std::max(1, options.supersample);
  const Camera big = scaled_camera(camera, s);
  const cv::Mat image = shade(mesh, big, rasterize_depth(mesh, big), options);
  if (s == 1) return image;
  cv::Mat out;
  cv::resize(image, out, cv::Size(camera.width, camera.height), 0.0, 0.0, cv::INTER_AREA);
  return out;
}

}  // namespace suiboku
