#include "core/pipeline/reselect.hpp"

#include "core/pipeline/paint_pipeline.hpp"
#include "core/strokes/stroke_selection.hpp"

namespace suiboku {

std::vector<std::uint64_t> reselect(const Project& project, float detail) {
  SelectionOptions options = project.options.selection;
  options.detail = detail;
  StrokeSet set = project.strokes;
  select_strokes(set, paper_mm_per_px(project.camera, project.painting.paper), options);
  std::vector<std::uint64_t> picked;
  for (const Stroke& s : set.strokes)
    if (s.picked) picked.push_back(s.id);
  return picked;
}

}  // namespace suiboku
