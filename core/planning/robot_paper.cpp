#include "core/planning/robot_paper.hpp"

namespace suiboku {

PaperLayout robot_paper_layout(const Calibration& c) {
  PaperLayout p;
  p.width_mm = static_cast<float>(c.paper.y_max - c.paper.y_min);
  p.height_mm = static_cast<float>(c.paper.x_max - c.paper.x_min);
  p.margin_mm = static_cast<float>(c.margin_mm);
  return p;
}

Eigen::Vector2f robot_to_paper_mm(const Eigen::Vector2d& xy, const Calibration& c) {
  return {static_cast<float>(xy.y() - c.paper.y_min), static_cast<float>(xy.x() - c.paper.x_min)};
}

ImageToPaper image_to_robot_paper(const ImageToRobot& m, const Calibration& c) {
  // u = y′ − y_min = s(x − x_c) + y′_o − y_min;  v = x′ − x_min = s(y − y_c) + x′_o − x_min.
  ImageToPaper p;
  p.scale_mm_per_px = static_cast<float>(m.s);
  p.offset_mm = {static_cast<float>(m.origin_mm.y() - c.paper.y_min - m.s * m.centroid_px.x()),
                 static_cast<float>(m.origin_mm.x() - c.paper.x_min - m.s * m.centroid_px.y())};
  return p;
}

}  // namespace suiboku
