// Stroke order for the robot (paper §VII): pen-up travel minimised by a nearest-neighbour tour
// improved by 2-opt, each stroke reversible unless the direction must be kept (brush direction
// matters in ink painting), or the artist's order as edited. Strokes are given by their end
// points; the tour starts from `home`.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace suiboku {

struct StrokeEnds {
  Eigen::Vector2d start, end;
};

struct OrderedStroke {
  std::size_t index = 0;  // into the input
  bool reversed = false;
};

std::vector<OrderedStroke> artist_order(std::size_t n);
std::vector<OrderedStroke> travel_order(const std::vector<StrokeEnds>& strokes,
                                        const Eigen::Vector2d& home, bool keep_direction);

// Pen-up travel of an order: home → first stroke's start, each end → next start.
double travel_length(const std::vector<StrokeEnds>& strokes,
                     const std::vector<OrderedStroke>& order, const Eigen::Vector2d& home);

}  // namespace suiboku
