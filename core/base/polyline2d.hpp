// Polyline2D: an image-space polyline, the vectorizer's output and the shape of a stroke.
//
//   points  k pixel positions (x right, y down; pixel (c, r) has its centre at (c + 0.5, r + 0.5))
//   closed  the last point joins the first
#pragma once

#include <Eigen/Core>
#include <vector>

namespace suiboku {

struct Polyline2D {
  std::vector<Eigen::Vector2f> points;
  bool closed = false;
  bool operator==(const Polyline2D&) const = default;
};

// Length in pixels (the closing segment included for loops).
float polyline_length(const Polyline2D& line);

// The part of an open polyline between arc lengths `from` and `to` (pixels, clamped to the line),
// its vertices in between kept and its ends interpolated.
Polyline2D sub_polyline(const Polyline2D& line, float from, float to);

// The polylines' point nearest to `p` if one lies within `tolerance`, else `p` (snapping a click
// to the model's lines).
Eigen::Vector2f snap_to_points(const std::vector<Polyline2D>& lines, const Eigen::Vector2f& p,
                               float tolerance);

// The distance from `p` to the open path through `points` (to its one point when it has one;
// infinity when it has none).
double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& points);

}  // namespace suiboku
