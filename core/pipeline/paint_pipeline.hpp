// The painting pipeline as stages over one camera, shared by the CLI's `paint` and the GUI's
// Extract (docs/design.md, "One run of the pipeline"): rough line drawing → simplified drawing →
// polylines (a Vectorization, so μ moves cheaply) → inside / outside → strokes with the default
// picks. Each stage is a function, so a caller re-runs only what is downstream of a change.
//
// The simplifier is explicit: SimplifierMode::Neural needs a loaded Simplifier (no silent
// fallback when it is missing); SimplifierMode::None vectorizes the rough drawing itself,
// binarised at half ink.
//
// Inputs   a Mesh, its Curvature, a Camera (W × H px), PaintOptions (lengths in mm on its paper),
//          the loaded Simplifier (null for SimplifierMode::None), StageHooks (progress, cancel)
// Outputs  PaintResult: rough, simplified (0 ink, 255 paper) and mask, CV_8UC1 of W × H each; the
//          Vectorization; polylines in image px, one Region each; the StrokeSet with its picks;
//          nullopt when cancelled between stages
// Errors   Error when Neural has no simplifier or its model cannot run (naming the model's file),
//          the paper's margins leave no room, or the selection's detail is outside [0, 1]
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string_view>

#include "core/ink/paper.hpp"
#include "core/lines/lines.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh.hpp"
#include "core/simplify/simplifier.hpp"
#include "core/strokes/stroke_selection.hpp"
#include "core/strokes/strokes.hpp"
#include "core/vectorize/polyline_joining.hpp"
#include "core/vectorize/vectorize.hpp"
#include "core/view/silhouette.hpp"

namespace suiboku {

enum class SimplifierMode : std::uint8_t { Neural, None };
std::string_view simplifier_mode_name(SimplifierMode m);  // "neural", "none"
std::optional<SimplifierMode> parse_simplifier_mode(std::string_view name);

// The paint options a user chooses (core/base/option_spec.hpp).
inline constexpr OptionSpec kPickOption{
    .key = "pick",
    .flag = "--pick",
    .kind = OptionKind::Choice,
    .value_name = "WHICH",
    .choices = "auto|outside|all|none",
    .default_text = "auto",
    .help =
        "the strokes picked at first: a painter's selection at --detail (auto), the outline "
        "(outside), every stroke or none"};
inline constexpr OptionSpec kSimplifierOption{
    .key = "mode",
    .flag = "--simplifier",
    .kind = OptionKind::Choice,
    .value_name = "MODE",
    .choices = "neural|none",
    .default_text = "neural",
    .help =
        "whether the CNN simplifier cleans the line drawing (neural; a missing model is an "
        "error) or the drawing is thresholded as it is (none)"};

inline constexpr OptionSpec kMinFragmentOption{
    .key = "min_fragment_mm",
    .unit = "mm",
    .range = {0, 1000, 6, 10},
    .help = "pieces of a line shorter than this join a neighbour, or are dropped as specks"};

struct PaintOptions {
  LineOptions lines;
  SimplifierMode simplifier = SimplifierMode::Neural;
  std::optional<float> simplifier_threshold;  // the model's own when unset
  VectorizeOptions vectorize;
  // Pieces of one line joined again (painter_polylines): the outline breaks only at sharp turns
  // (cusps, T-junctions), inner lines only where they stop running smoothly on.
  JoinOptions outline_join{.max_gap_px = 20.0f, .max_turn_deg = 45.0f};
  JoinOptions inner_join{.max_gap_px = 20.0f, .max_turn_deg = 40.0f};
  // Pieces shorter than this join their neighbour at any reasonable turn; what is still shorter
  // after joining is dropped as a speck.
  float min_fragment_mm = static_cast<float>(kMinFragmentOption.range.default_value);
  SilhouetteOptions silhouette;
  DefaultPick pick = DefaultPick::Auto;
  SelectionOptions selection;  // the automatic pick's detail and score (pick Auto)
  // The sheet the strokes are measured on (lengths in mm); a project keeps it equal to its
  // painting's paper.
  PaperLayout paper;
  Thickness thickness;
  StrokeStyle style;
};

// Visible lines drawn as the simplifier's input (faded SCs and ARs, the default widths).
cv::Mat rough_drawing(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                      const LineOptions& options);
// Binary drawing for the vectorizer (0 ink, 255 paper). Throws Error when the mode is Neural and
// no simplifier is given.
cv::Mat simplified_drawing(const cv::Mat& rough, const PaintOptions& options,
                           const Simplifier* simplifier);

// Millimetres on the options' paper per image pixel of the camera (core/ink/paper.hpp).
float paper_mm_per_px(const Camera& camera, const PaperLayout& paper);

// The vectorization at μ as a painter's lines: pieces classified inside / outside, each region's
// pieces joined where one line continues (core/vectorize/polyline_joining.hpp, fragments under
// min_fragment_mm to their neighbour; on the outline, pieces under the selection's min_length_mm,
// as an outside stroke is always picked), joined polylines still shorter than min_fragment_mm
// dropped, an outside one still shorter than min_length_mm counted inside (a speck of the
// outline: never auto-picked, still there for the Pick tool), and an outside polyline that runs
// beside a longer outside one (within the selection's clearance: a doubled silhouette) counted
// inside. One region per polyline.
struct RegionPolylines {
  std::vector<Polyline2D> polylines;
  std::vector<Region> regions;
};
RegionPolylines painter_polylines(const Vectorization& vectorization, float mu, const cv::Mat& mask,
                                  float mm_per_px, const PaintOptions& options);

// Strokes for them, each with its strength in the rough drawing (line_strength), picked by the
// options' default pick (Auto: select_strokes at the options' detail).
StrokeSet painter_strokes(const RegionPolylines& lines, const cv::Mat& rough, float mm_per_px,
                          const PaintOptions& options);

struct PaintResult {
  cv::Mat rough, simplified, mask;                     // CV_8UC1 each, the camera's size
  std::shared_ptr<const Vectorization> vectorization;  // of `simplified`, to re-split at a new μ
  std::vector<Polyline2D> polylines;                   // split at options.vectorize.mu
  std::vector<Region> regions;                         // one per polyline
  StrokeSet strokes;
};

// Progress and cancellation of a long run: next(percent, stage) reports the stage about to run
// and is false when the caller asked to stop (polled between stages, never inside one).
struct StageHooks {
  std::function<void(int percent, const char* stage)> progress;
  std::function<bool()> cancelled;
  bool next(int percent, const char* stage) const;
};

// The stages after the camera, in order; nullopt when cancelled between two of them.
std::optional<PaintResult> paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                                 const PaintOptions& options, const Simplifier* simplifier,
                                 const StageHooks& hooks);
PaintResult paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                  const PaintOptions& options, const Simplifier* simplifier);

}  // namespace suiboku
