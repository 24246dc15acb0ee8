// The robot program (paper §VI–VII): picked strokes → optimized B-spline samples (core/
// stroke_fit.hpp) → robot millimetres by the paper's axis-swapped map
//   x′ = s (y − y_c) + x′_o,   y′ = s (x − x_c) + y′_o
// (s fitted so the painting fills the calibrated paper inside its margin; (x_c, y_c) the samples'
// centroid, (x′_o, y′_o) the paper's centre) and descents h − h_tip = w·t + b from each sample's
// width (or, when the calibration has a measured monotone table, interpolated through it:
// core/robot/calibration.hpp descent_curve) → ink actions per style → ordered strokes → moves with
// trapezoidal timing.
//
// Actions: A_tran (travel at the safe plane h_0), A_dip (down λ·L_brush into an ink stone, dwell
// T_dip), A_scrape (drag across the stone's rim while rising, to shed ink). Noutan gradient is
// Eq. 4 exactly — four cross-wise light-ink dips, each dragged to
// P_light + ((−1)^n r cos π/4, (−1)^⌊n/2⌋ r sin π/4) and scraped, then a dip in the thick ink —
// whenever the brush would begin to run dry (core/ink/brush_model.hpp: the load replayed on the
// brush model the simulated arm paints with, capacity_share of the area before D_kasure reaches the
// dry onset); Noutan thick / light dip in one stone likewise; all Noutans re-dip inside a long
// stroke too, resuming with a small overlap. Kasure takes one dip of its T_dip before each stroke
// (its dryness must start afresh) and never re-dips inside it. The naive
// plan (dip_every_stroke) loads the brush before every stroke.
//
// Safety: every target is checked before the program is returned — reachable within the joint
// limits, on the paper (strokes) or inside an ink stone (dips) or at the safe plane (travel), and
// never below the lowest allowed brush height. A program that fails is refused whole: Error names
// the stroke and the point. Before any robot sample is made, the drawn length on the sheet is held
// to kMaxStrokeDrawnMm per stroke and kMaxProgramDrawnMm in all (20000 strokes zigzagging across
// the image would otherwise be sampled every millimetre into hundreds of millions of moves).
//
// Inputs   a StrokeSet (shapes in image px, widths in simulation px), a Calibration (robot mm,
//          mm/s, s), ProgramOptions; parse_program: JSON text and its source's name
// Outputs  a RobotProgram: Motions (targets in robot mm, speeds in mm/s, durations in s), its
//          summary and the image → robot map; program_to_json: the JSON text
// Errors   Error: nothing picked, no room inside the margin, a drawn length over its cap, an
//          unsafe target (naming motion and stroke); parse_program: naming `source` and the field
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/enum_names.hpp"
#include "core/ink/ink_model.hpp"
#include "core/planning/stroke_fit.hpp"
#include "core/planning/stroke_order.hpp"
#include "core/robot/calibration.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku {

inline constexpr double kMaxStrokeDrawnMm = 5000.0;     // 5 m: 25 widths of an A4 sheet
inline constexpr double kMaxProgramDrawnMm = 200000.0;  // 200 m: hours of drawing

// How the arm moves: what the safety check and the simulator tell apart.
enum class MotionKind : std::uint8_t { Travel, Lower, Draw, Lift, Dip, Scrape, Dwell };
constexpr std::array<std::string_view, 7> enum_names(MotionKind) {
  return {"travel", "lower", "draw", "lift", "dip", "scrape", "dwell"};
}

// Which step of the plan a motion belongs to: the paper's actions (Eq. 4: A_tran to a place,
// A_dip into a stone, A_scrape on its rim), the stroke itself, the pivot that turns the bent brush
// before a led stroke, the lift after it, the way home, and the lift that starts a resumed drawing.
enum class MotionAction : std::uint8_t {
  Travel,
  Dip,
  Scrape,
  Stroke,
  Pivot,
  Lift,
  Home,
  ResumeLift
};
constexpr std::array<std::string_view, 8> enum_names(MotionAction) {
  return {"A_tran", "A_dip", "A_scrape", "stroke", "pivot", "lift", "home", "resume lift"};
}

struct Motion {
  MotionKind kind = MotionKind::Travel;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double speed_mm_s = 0.0;
  double duration_s = 0.0;      // trapezoidal estimate (or the dwell)
  std::uint64_t stroke_id = 0;  // 0: not part of a stroke
  MotionAction action = MotionAction::Travel;
};

struct ProgramOptions {
  bool artist_order = false;  // as edited; otherwise travel-minimising
  // Lead the handle so that the calibrated brush's contact follows the fitted curve
  // (core/robot/brush_lag.hpp; nothing changes when the calibration has no lag).
  bool compensate_lag = true;
  bool keep_direction = false;
  bool dip_every_stroke = false;  // the naive plan: load before every stroke
  StrokeFitOptions fit;
  double sample_step_mm = 1.0;
  double capacity_share = 0.9;  // re-dip after this share of the area a load paints before drying
  double scrape_keep = 0.85;    // share of the ink a scrape leaves (core/ink/brush_model.hpp)
  int resume_overlap_samples = 3;
  InkOptions ink;
  // The strokes' image (the project's camera: core/pipeline/project_program.hpp sets it), so that
  // the plan maps it to the sheet as the preview maps it to its paper and the scale never grows
  // past the image's own fit (core/planning/image_to_robot.hpp); 0: the strokes' own extent.
  int image_width_px = 0, image_height_px = 0;
};

struct ProgramSummary {
  int strokes = 0, dips = 0;
  double drawn_mm = 0.0, travel_mm = 0.0;
  double travel_artist_mm = 0.0, travel_ordered_mm = 0.0;  // pen-up travel of both orders
  double time_s = 0.0;
  double scale_mm_per_px = 0.0;
};

// The image → robot map for a set of image points (the paper's axis swap), fitted to the paper.
struct ImageToRobot {
  double s = 1.0;
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero(), origin_mm = Eigen::Vector2d::Zero();
  Eigen::Vector2d map(const Eigen::Vector2d& px) const {
    return {s * (px.y() - centroid_px.y()) + origin_mm.x(),
            s * (px.x() - centroid_px.x()) + origin_mm.y()};
  }
  Eigen::Vector2d unmap(const Eigen::Vector2d& robot_xy) const {  // map's inverse
    return {(robot_xy.y() - origin_mm.y()) / s + centroid_px.x(),
            (robot_xy.x() - origin_mm.x()) / s + centroid_px.y()};
  }
};
// A stroke whose wanted widths the calibration's width law cannot paint: narrower than the
// narrowest it measured, or wider than the widest (core/robot/descent_fit.hpp WidthLaw).
struct WidthWarning {
  std::uint64_t stroke_id = 0;
  double wanted_min_mm = 0.0, wanted_max_mm = 0.0;    // the stroke's widths outside the law
  double painted_min_mm = 0.0, painted_max_mm = 0.0;  // what the arm paints for them
};
// "stroke 3: widths 1.62–2.01 mm are narrower than the calibration measured (2.96 mm): the arm
// paints them 2.96 mm wide" (a calibration without a table: "… than the brush paints touching
// the paper by the calibration's line (0.68 mm) …").
std::string describe(const WidthWarning& w, const WidthLaw& law);

struct RobotProgram {
  std::vector<Motion> motions;
  ProgramSummary summary;
  ImageToRobot image_map;                    // where the strokes' image pixels went
  std::vector<WidthWarning> width_warnings;  // not stored in the program file
};

// Without an image (ProgramOptions::image_width_px 0): centred on the points' centroid, scaled so
// the farthest reaches the sheet's margin. With one, map_to_robot uses fit_frame_to_robot
// (core/planning/image_to_robot.hpp), the preview's frame.
ImageToRobot fit_image_to_robot(const std::vector<Eigen::Vector2d>& points_px,
                                const Calibration& c);

// The Eq. 4 action sequence (without the final stroke) as motions, for tests and the planner.
std::vector<Motion> noutan_actions(const Calibration& c, const StrokeStyle& style);

// The phases of plan_program, in the order it runs them; each a function of its inputs.
//   fit    each picked stroke's optimized B-spline in image pixels (core/planning/stroke_fit.hpp)
//   map    the image → robot map fitted to all of them, each resampled every sample_step_mm and
//          lowered by the descent of its width: robot paths in millimetres
//   order  the artist's order or the travel-minimising one (core/planning/stroke_order.hpp)
//   ink    each path, in its drawing direction, led for the brush's lag (lead_path); the motions:
//   home, the brush loaded when spent (Kasure: every stroke), CP runs split
//          where a Noutan load runs out, resumed with an overlap; untimed but for the dwells
//   time   each move's trapezoid; a run of Draw moves is one blended trapezoid on its last move
//   check  every target safe, or Error naming the motion, its stroke and its place
struct FittedStroke {
  std::uint64_t id = 0;
  StrokeStyle style;
  Thickness thickness;
  StrokeFit fit;
};
std::vector<FittedStroke> fit_picked_strokes(const StrokeSet& strokes, const ProgramOptions& o);

struct RobotPath {
  std::uint64_t id = 0;
  StrokeStyle style;
  std::vector<Eigen::Vector3d> points;  // robot mm, z the brush tip (paper plane − descent)
  std::vector<double> width_mm;         // per point
  // Led paths only (lead_path): where the contact is meant to be at each point — a run that
  // starts at a point sets the brush down there — and the points the brush is lifted before and
  // set down on (a pivot at a sharp turn).
  std::vector<Eigen::Vector3d> contact;
  std::vector<bool> pivot;
};
struct MappedStrokes {
  ImageToRobot map;
  std::vector<RobotPath> paths;  // in the fitted strokes' order
  std::vector<WidthWarning> width_warnings;
};
// Throws Error when nothing is picked or the paper leaves no room.
MappedStrokes map_to_robot(std::vector<FittedStroke> fitted, const Calibration& c,
                           const PaperPlane& plane, const ProgramOptions& o);

struct PathOrder {
  std::vector<OrderedStroke> order;  // indices into the paths, and whether each is reversed
  double travel_artist_mm = 0.0, travel_ordered_mm = 0.0;
};
PathOrder order_paths(const std::vector<RobotPath>& paths, const Calibration& c,
                      const ProgramOptions& o);

// The handle path that makes the calibrated brush's contact follow `p` in its drawing direction
// (core/robot/brush_lag.hpp compensate_path), kept on the paper; `p` unchanged when the
// calibration has no lag.
RobotPath lead_path(const RobotPath& p, const Calibration& c, const PaperPlane& plane);

struct InkedMotions {
  std::vector<Motion> motions;
  int strokes = 0, dips = 0;
  double drawn_mm = 0.0;
};
InkedMotions ink_paths(const std::vector<RobotPath>& paths, const std::vector<OrderedStroke>& order,
                       const Calibration& c, const PaperPlane& plane, const ProgramOptions& o);

void time_motions(std::vector<Motion>& motions, const Calibration& c);
// Throws Error naming the first unsafe motion.
void check_program(const std::vector<Motion>& motions, const Calibration& c,
                   const PaperPlane& plane);

// fit → map → order → ink → time → check, and the summary.
RobotProgram plan_program(const StrokeSet& strokes, const Calibration& calibration,
                          const ProgramOptions& options = {});

// Throws Error naming `what` when a target is unsafe.
void check_motion(const Motion& m, const Calibration& c, const std::string& what);

std::string program_to_json(const RobotProgram& program);
// Reads what program_to_json wrote; throws Error naming `source` and the field.
RobotProgram parse_program(const std::string& text, const std::string& source);

}  // namespace suiboku
