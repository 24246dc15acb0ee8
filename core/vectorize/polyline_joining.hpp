// Polyline joining: pieces of one line that the drawing broke — a gap the simplifier left, a
// T-junction where a contour ends behind another, a round corner the He–Yung split cut (paper
// §IV.C) — become one polyline again, so that a silhouette breaks only where a painter lifts the
// brush and an inner feature line is one stroke (issue "strokes a painter would draw", items 1, 2).
//
// Two open ends join when they lie within max_gap_px and the line continues smoothly across the
// joint: the two ends' outward tangents (over tangent_px of arc) are opposite within
// max_turn_deg, and, across a gap longer than two pixels, the gap's own direction turns no more
// than that from either tangent. A fragment (shorter than fragment_px) joins its neighbour at a
// turn of up to fragment_max_turn_deg: a speck of a broken or faceted outline belongs to the line
// beside it, not to a stroke of its own. The best joints (least turn, then least gap) are made
// first; an end joins once; a chain whose two ends meet closes into a loop. Gaps are bridged by
// points one pixel apart. Closed input polylines are kept as they are.
//
//   in:   polylines in image pixels (the vectorizer's, one point per pixel)
//   out:  the joined polylines, each made of whole input polylines in order; `sources` (when
//         given) receives, per output, the indices of its inputs
#pragma once

#include <vector>

#include "core/base/option_spec.hpp"
#include "core/base/polyline2d.hpp"

namespace suiboku {

struct JoinOptions {
  // The gap and the turn a joint may bridge (core/base/option_spec.hpp): the defaults, and the
  // ranges a project file's painter options are held to.
  static constexpr OptionSpec kGapOption{
      .key = "join_max_gap_px",
      .value_name = "PX",
      .unit = "px",
      .range = {0, 1000, 12, 1},
      .help = "the widest gap between two pieces' ends that a joint bridges"};
  static constexpr OptionSpec kOutlineTurnOption{
      .key = "outline_max_turn_deg",
      .value_name = "DEG",
      .unit = "deg",
      .range = {0, 180, 35, 1},
      .help = "the sharpest turn a joint of two outline pieces may make"};
  static constexpr OptionSpec kInnerTurnOption{
      .key = "inner_max_turn_deg",
      .value_name = "DEG",
      .unit = "deg",
      .range = {0, 180, 35, 1},
      .help = "the sharpest turn a joint of two inner pieces may make"};

  float max_gap_px = kGapOption.range.default_value;
  float max_turn_deg = kOutlineTurnOption.range.default_value;
  float tangent_px = 8.0f;
  float fragment_px = 0.0f;  // 0: no fragment rule
  float fragment_max_turn_deg = 120.0f;
};

std::vector<Polyline2D> join_polylines(const std::vector<Polyline2D>& lines,
                                       const JoinOptions& options = {},
                                       std::vector<std::vector<int>>* sources = nullptr);

}  // namespace suiboku
