#include "tests/support/line_sets.hpp"

namespace suiboku::test {

Polyline image_polyline(LineType type, const std::vector<Eigen::Vector2f>& image, bool closed) {
  Polyline p;
  p.type = type;
  p.image = image;
  for (const Eigen::Vector2f& q : image) p.points.emplace_back(q.x(), q.y(), 0.0f);
  p.strength.assign(image.size(), 1.0f);
  p.closed = closed;
  return p;
}

LineOptions only_lines(LineType type) {
  LineOptions o;
  o.types = LineTypeSet{}.add(type);
  return o;
}

Camera square_camera(const Mesh& mesh, const OrbitView& view, int size) {
  return orbit_camera(view, mesh.center, mesh.radius, mesh.V, size, size);
}

}  // namespace suiboku::test
