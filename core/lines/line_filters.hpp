// Whole-drawing filters over a LineSet: keep what a cleaner drawing keeps.
#pragma once

#include "core/lines/line_types.hpp"

namespace suiboku {

// Image length of a polyline in pixels (closing segment included for loops).
float image_length(const Polyline& line);

// Drops polylines of the given types whose image is shorter than `min_length_px`.
void remove_short_polylines(LineSet& lines, float min_length_px,
                            LineTypeSet types = LineTypeSet::all());

// Drops the hidden pieces.
void remove_hidden_polylines(LineSet& lines);

// Sets every strength to 1: lines drawn opaque whatever their fade.
void make_opaque(LineSet& lines);

}  // namespace suiboku
