#include "core/view/up_axis.hpp"

#include <array>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace suiboku {
namespace {

constexpr std::array<std::string_view, 6> kNames{"x", "-x", "y", "-y", "z", "-z"};

int axis_index(UpAxis up) {
  return static_cast<int>(up) / 2;
}
double axis_sign(UpAxis up) {
  return static_cast<int>(up) % 2 ? -1.0 : 1.0;
}

}  // namespace

std::string_view up_axis_name(UpAxis up) {
  return kNames[static_cast<std::size_t>(up)];
}

std::optional<UpAxis> parse_up_axis(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<UpAxis>(i);
  return std::nullopt;
}

Eigen::Vector3d up_vector(UpAxis up) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis_index(up)] = axis_sign(up);
  return v;
}

Eigen::Vector3d front_vector(UpAxis up) {
  switch (up) {
    case UpAxis::PosY:
    case UpAxis::PosX:
    case UpAxis::NegX:
      return {0.0, 0.0, 1.0};
    case UpAxis::NegY:
      return {0.0, 0.0, -1.0};
    case UpAxis::PosZ:
      return {0.0, -1.0, 0.0};
    case UpAxis::NegZ:
      return {0.0, 1.0, 0.0};
  }
  return {0.0, 0.0, 1.0};
}

float base_support(const RowMatrixX3f& V, UpAxis up, float base_fraction) {
  if (V.rows() < 3) return 0.0f;
  const int a = axis_index(up), b = (a + 1) % 3, c = (a + 2) % 3;
  const float s = static_cast<float>(axis_sign(up));
  const Eigen::VectorXf height = s * V.col(a);
  const float low = height.minCoeff(), extent = height.maxCoeff() - low;
  std::vector<cv::Point2f> base;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (height[i] <= low + base_fraction * extent) base.emplace_back(V(i, b), V(i, c));
  const float box =
      (V.col(b).maxCoeff() - V.col(b).minCoeff()) * (V.col(c).maxCoeff() - V.col(c).minCoeff());
  if (base.size() < 3 || !(box > 0.0f)) return 0.0f;
  std::vector<cv::Point2f> hull;
  cv::convexHull(base, hull);
  return static_cast<float>(cv::contourArea(hull)) / box;
}

UpAxis guess_up_axis(const Mesh& mesh, const UpAxisGuessOptions& options) {
  const float y = base_support(mesh.V, UpAxis::PosY, options.base_fraction);
  const float z = base_support(mesh.V, UpAxis::PosZ, options.base_fraction);
  return z > options.z_preference * y ? UpAxis::PosZ : UpAxis::PosY;
}

}  // namespace suiboku
