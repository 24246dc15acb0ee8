// Chaining: joins line segments that share an end key (an edge crossing, a vertex, a face
// centre) into polylines. A key shared by exactly two segment ends is a joint; a key with one end,
// or with three or more (a junction), ends the chains there. Loops come out closed.
#pragma once

#include <vector>

#include "core/lines/line_types.hpp"

namespace suiboku {

struct LineSegment {
  Eigen::Vector3f p[2];
  float strength[2] = {1.0f, 1.0f};
  int key[2] = {-1, -1};  // -1: a free end that joins nothing
};

// Appends the chains of `segments` (all of one type) to `out`. `key_count` bounds the keys;
// `workspace` is scratch memory reused between calls (resized as needed, left all -1).
void chain_segments(const std::vector<LineSegment>& segments, LineType type, int key_count,
                    std::vector<int>& workspace, std::vector<Polyline>& out);

}  // namespace suiboku
