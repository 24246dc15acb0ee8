// Side-by-side strokes: two strokes that run next to each other on the paper (within 1.5 mm over
// more than 20 % of the shorter one) read as one doubled, smudged line, which an ink painter
// never draws (issue "strokes a painter would draw"; the paper's "non-overlapping lines", §V).
//
// A SideBySideGrid holds strokes sampled every pixel in a uniform grid of cells one distance wide,
// so that a stroke's run beside every other is counted in time linear in its length. A sample
// counts as beside stroke j when it lies within the distance of j and farther than the distance
// from j's end points and from its own: strokes that meet end to end or at a T are not "side by
// side". The run is measured on the shorter stroke and compared with its length.
//
//   lines     image polylines (pixels); mm_per_px the image-to-paper scale
#pragma once

#include <cstddef>
#include <vector>

#include "core/base/polyline2d.hpp"

namespace suiboku {

struct SideBySideOptions {
  float distance_mm = 1.5f;
  float min_fraction = 0.2f;  // of the shorter stroke's length
};

// Points every `step` pixels along a polyline (its end points included; loops round).
std::vector<Eigen::Vector2f> sample_polyline(const Polyline2D& line, float step = 1.0f);

class SideBySideGrid {
 public:
  SideBySideGrid(float distance_px, int width_px, int height_px);
  // Adds stroke `id` (ids are small integers, used as indices).
  void add(std::size_t id, const Polyline2D& line);
  // For every stroke in the grid, how many of `line`'s one-pixel samples lie beside it.
  std::vector<std::size_t> run_beside(const Polyline2D& line) const;
  // Arc lengths (pixels) of the leading and of the trailing run of an open `line` whose one-pixel
  // samples all lie beside some stroke of the grid (as run_beside counts them, the line's own
  // ends not excused); the whole length twice when every sample does.
  std::pair<float, float> end_runs_beside(const Polyline2D& line) const;
  // Samples (one per pixel of length) of stroke `id` when it was added.
  std::size_t samples_of(std::size_t id) const { return id < counts_.size() ? counts_[id] : 0; }

 private:
  struct Sample {
    Eigen::Vector2f p;
    std::size_t id;
  };
  std::size_t cell_of(const Eigen::Vector2f& p) const;
  bool near_ends(std::size_t id, const Eigen::Vector2f& p) const;
  bool beside_any(const Eigen::Vector2f& p) const;
  float distance_px_;
  int cols_, rows_;
  std::vector<std::vector<Sample>> cells_;
  std::vector<std::vector<Eigen::Vector2f>> ends_;  // per id: the open ends
  std::vector<std::size_t> counts_;
};

// Whether a run of `run` samples beside the other stroke makes the two side by side.
bool is_side_by_side(std::size_t run, std::size_t samples_a, std::size_t samples_b,
                     const SideBySideOptions& options = {});

// Pairs (i < j) of the given polylines that run side by side, the run measured on the shorter of
// the two.
std::vector<std::pair<std::size_t, std::size_t>> side_by_side_pairs(
    const std::vector<Polyline2D>& lines, float mm_per_px, const SideBySideOptions& options = {});

}  // namespace suiboku
