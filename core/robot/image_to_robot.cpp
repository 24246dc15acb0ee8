#include "core/robot/image_to_robot.hpp"

#include <algorithm>

#include "core/base/error.hpp"

namespace suiboku {

PaintingFrame program_frame(const StrokeSet& set, const ProgramOptions& o) {
  if (std::none_of(set.strokes.begin(), set.strokes.end(),
                   [](const Stroke& s) { return s.picked; }))
    throw Error("nothing to paint: no picked stroke");
  if (o.image_width_px > 0 && o.image_height_px > 0)
    return painting_frame(set, o.image_width_px, o.image_height_px);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const Stroke& s : set.strokes)
    if (s.picked)
      for (const Eigen::Vector2f& p : s.shape.points) {
        lo = lo.cwiseMin(p.cast<double>());
        hi = hi.cwiseMax(p.cast<double>());
      }
  PaintingFrame f{0.5 * (lo + hi), 0.5 * (hi - lo)};
  const double longer = f.half_extent_px.maxCoeff();
  if (!(longer > 0.0)) throw Error("nothing to paint: the picked strokes are a single point");
  f.half_extent_px = f.half_extent_px.cwiseMax(Eigen::Vector2d::Constant(longer * 1e-3));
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
