// Automatic selection of expressive strokes (the paper's future work, §VIII; issue "strokes a
// painter would draw", item 4): which vectorized strokes the painting draws by default, from the
// outline only (detail 0) to a rich drawing (detail 1). The artist's Pick tool overrides it.
//
//   outside strokes (on the outer silhouette, §V.B) are always picked;
//   each inside stroke scores   score = L · s²
//     L  its length on the paper in mm (a stroke under min_length_mm scores 0: a dot, not a line)
//     s  its strength in [0, 1]: the mean ink of the rough line drawing along it (line_strength),
//        i.e. the fade of suggestive contours and apparent ridges (their curvature salience over
//        the threshold) and 1 for occluding contours, creases and boundaries;
//   inside strokes are taken best score first while score ≥ S(detail), the geometric blend
//   S = S_sparse^(1−d) · S_rich^d, or while fewer than floor(d · floor_inside) are taken and
//   score ≥ S_rich (the floor, relative to the drawing's own candidates), at most
//   ceil(d · max_inside) of them, and a candidate that would run beside a stroke already picked
//   (core/strokes/side_by_side.hpp at the clearance below: its closeness to the strokes already
//   picked) is passed over.
// The candidates at a detail are a prefix of one fixed order, so raising the detail never unpicks
// a stroke, and detail 0 picks exactly the outside strokes. Strokes the artist drew keep their
// pick.
#pragma once

#include <opencv2/core.hpp>

#include "core/base/option_spec.hpp"
#include "core/strokes/side_by_side.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku {

// How many inner lines the automatic selection keeps: 0 … 1 in the GUI's steps of 0.05, 0.5 by
// default (core/base/option_spec.hpp).
inline constexpr OptionSpec kDetailOption{
    .key = "detail",
    .flag = "--detail",
    .value_name = "X",
    .range = {0, 1, 0.5, 20},
    .help = "with --pick auto, which inner lines the painting draws: 0 the outline only, 1 rich",
    .label = SUIBOKU_TRANSLATE_NOOP("suiboku::OptionSpec", "Detail")};
inline constexpr float kMinDetail = kDetailOption.range.min, kMaxDetail = kDetailOption.range.max;

struct SelectionOptions {
  float detail = kDetailOption.range.default_value;  // 0 outline only … 1 rich
  float min_length_mm = 10.0f;                       // shorter inside strokes are never picked
  float score_sparse_mm = 60.0f;  // S at detail 0+ (a full-strength inner line this long)
  float score_rich_mm = 5.0f;     // S at detail 1
  int max_inside = 60;            // inside strokes at detail 1
  // The floor: at detail d, at least floor(d · floor_inside) inside strokes (3 at the default)
  // when the drawing has that many scoring at least S(1) and clear of the strokes picked, even
  // below S(d). A sparse drawing (a smooth mesh, a view with few feature lines) keeps its own
  // best inner lines at the default detail instead of none.
  int floor_inside = 6;
  // Closeness to the strokes already picked: the side-by-side rule at the width of the brush
  // (t_max = 25 simulation pixels is 4.4 mm on the default sheet), stricter than the 1.5 mm the
  // statistics count, so that no two picked lines blur into one.
  SideBySideOptions clearance{.distance_mm = 3.0f, .min_fraction = 0.2f};
  SideBySideOptions side_by_side;  // the statistics' rule (1.5 mm), never broken either
};

// Mean darkness (0 paper … 1 black) of a CV_8UC1 drawing along the polyline, each point taking
// the darkest pixel within `radius_px` (the vectorized line may sit a pixel off the drawn one).
float line_strength(const Polyline2D& line, const cv::Mat& drawing, int radius_px = 2);

// The score above, for one inside stroke.
float selection_score(const Stroke& stroke, float mm_per_px, const SelectionOptions& options = {});

// Sets `picked` on every vectorized stroke of the set. Throws Error for a detail outside [0, 1].
void select_strokes(StrokeSet& strokes, float mm_per_px, const SelectionOptions& options = {});

}  // namespace suiboku
