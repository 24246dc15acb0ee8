// Re-select at a detail (issue "strokes a painter would draw", item 4: the GUI's detail slider):
// the project's strokes picked anew by the automatic selection (core/strokes/stroke_selection.hpp)
// at `detail`, on the project's own paper, as `paint --detail` would pick them. Outside strokes
// stay picked, strokes the artist drew keep their pick; a pick made by hand on a vectorized
// inside stroke gives way to the selection (the slider is one undo step, so Undo brings it back).
// Nothing here changes the project.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pipeline/project.hpp"

namespace suiboku {

// The ids picked at `detail`, in the strokes' order. Throws Error for a detail outside
// [kMinDetail, kMaxDetail].
std::vector<std::uint64_t> reselect(const Project& project, float detail);

}  // namespace suiboku
