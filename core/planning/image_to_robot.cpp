#include "core/planning/image_to_robot.hpp"

#include <algorithm>

#include "core/base/error.hpp"

namespace suiboku {

PaintingFrame program_frame(const std::vector<Eigen::Vector2d>& samples, int width_px,
                            int height_px) {
  if (samples.empty()) throw Error("nothing to paint: no picked stroke");
  if (width_px <= 0 || height_px <= 0) throw Error("the image to place on the paper is empty");
  PaintingFrame f;
  f.centre_px = {0.5 * width_px, 0.5 * height_px};
  f.half_extent_px = f.centre_px;
  for (const Eigen::Vector2d& p : samples)
    f.half_extent_px = f.half_extent_px.cwiseMax((p - f.centre_px).cwiseAbs());
  return f;
}

ImageToRobot fit_frame_to_robot(const PaintingFrame& frame, const Calibration& c) {
  ImageToRobot m;
  m.centroid_px = frame.centre_px;
  m.origin_mm = {0.5 * (c.paper.x_min + c.paper.x_max), 0.5 * (c.paper.y_min + c.paper.y_max)};
  // Image y runs along robot x, image x along robot y.
  const double room_x = 0.5 * (c.paper.x_max - c.paper.x_min) - c.margin_mm;
  const double room_y = 0.5 * (c.paper.y_max - c.paper.y_min) - c.margin_mm;
  if (room_x <= 0.0 || room_y <= 0.0) throw Error("the paper's margin leaves no room to paint");
  m.s = std::min(room_x / frame.half_extent_px.y(), room_y / frame.half_extent_px.x());
  return m;
}

}  // namespace suiboku
