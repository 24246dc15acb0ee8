#include "core/planning/robot_program.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/base/error.hpp"
#include "core/base/fixed_text.hpp"
#include "core/ink/brush_model.hpp"
#include "core/planning/image_to_robot.hpp"
#include "core/planning/stroke_order.hpp"
#include "core/robot/trapezoid.hpp"
#include "core/strokes/thickness.hpp"

namespace suiboku {
namespace {

// Appends a straight move to `target` at `speed` (timed later, by time_motions).
void move(std::vector<Motion>& out, MotionKind kind, const Eigen::Vector3d& target, double speed,
          std::uint64_t stroke, MotionAction action) {
  Motion m;
  m.kind = kind;
  m.target = target;
  m.speed_mm_s = speed;
  m.stroke_id = stroke;
  m.action = action;
  out.push_back(m);
}

void dwell(std::vector<Motion>& out, double seconds, MotionAction action) {
  Motion m = out.back();
  m.kind = MotionKind::Dwell;
  m.speed_mm_s = 0.0;
  m.duration_s = seconds;
  m.action = action;
  out.push_back(m);
}

double safe_z(const Calibration& c, const PaperPlane& plane, const Eigen::Vector2d& p) {
  return std::max(plane.z(p), std::max(c.light.surface_z_mm, c.thick.surface_z_mm)) +
         c.safe_height_mm;
}

// A_tran to above `at`, A_dip λ·L_brush into the stone for T_dip, back up to its surface.
void dip(std::vector<Motion>& out, const Calibration& c, const PaperPlane& plane,
         const InkStone& stone, const Eigen::Vector2d& at, double lambda, double seconds) {
  const double high = safe_z(c, plane, at);
  const double v = c.travel_speed_mm_s;
  move(out, MotionKind::Travel, {at.x(), at.y(), high}, v, 0, MotionAction::Travel);
  move(out, MotionKind::Dip, {at.x(), at.y(), stone.surface_z_mm - lambda * c.brush_length_mm}, v,
       0, MotionAction::Dip);
  dwell(out, seconds, MotionAction::Dip);
}

// A_scrape: from inside the stone at its surface, drag over the rim point and out, rising.
void scrape(std::vector<Motion>& out, const Calibration& c, const InkStone& stone,
            const Eigen::Vector2d& rim) {
  const double v = 0.5 * c.travel_speed_mm_s;
  move(out, MotionKind::Scrape, {rim.x(), rim.y(), stone.surface_z_mm}, v, 0, MotionAction::Scrape);
  const Eigen::Vector2d out_dir = (rim - stone.centre).normalized();
  const Eigen::Vector2d beyond = stone.centre + out_dir * stone.radius_mm * 0.98;
  move(out, MotionKind::Scrape, {beyond.x(), beyond.y(), stone.surface_z_mm + 3.0}, v, 0,
       MotionAction::Scrape);
}

}  // namespace

ImageToRobot fit_image_to_robot(const std::vector<Eigen::Vector2d>& pts, const Calibration& c) {
  if (pts.empty()) throw Error("nothing to paint: no picked stroke");
  Eigen::Vector2d lo = pts.front(), hi = pts.front(), sum = Eigen::Vector2d::Zero();
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    sum += p;
  }
  ImageToRobot m;
  m.centroid_px = sum / static_cast<double>(pts.size());
  m.origin_mm = {0.5 * (c.paper.x_min + c.paper.x_max), 0.5 * (c.paper.y_min + c.paper.y_max)};
  // Image y runs along robot x, image x along robot y; the farther side from the centroid must
  // stay inside the margin.
  const double room_x = 0.5 * (c.paper.x_max - c.paper.x_min) - c.margin_mm;
  const double room_y = 0.5 * (c.paper.y_max - c.paper.y_min) - c.margin_mm;
  if (room_x <= 0.0 || room_y <= 0.0) throw Error("the paper's margin leaves no room to paint");
  const double reach_y = std::max(hi.y() - m.centroid_px.y(), m.centroid_px.y() - lo.y());
  const double reach_x = std::max(hi.x() - m.centroid_px.x(), m.centroid_px.x() - lo.x());
  m.s = std::min(reach_y > 0 ? room_x / reach_y : 1e9, reach_x > 0 ? room_y / reach_x : 1e9);
  if (m.s >= 1e9) m.s = 1.0;
  return m;
}

namespace {

std::vector<Motion> noutan_motions(const Calibration& c, const PaperPlane& plane,
                                   const StrokeStyle& style) {
  std::vector<Motion> out;
  const double r = c.light.radius_mm, k = std::numbers::pi / 4.0;
  for (int n = 1; n <= 4; ++n) {
    dip(out, c, plane, c.light, c.light.centre, style.dipped_ratio, style.dip_time_s);
    const Eigen::Vector2d rim =
        c.light.centre + Eigen::Vector2d((n % 2 ? -1.0 : 1.0) * r * std::cos(k),
                                         ((n / 2) % 2 ? -1.0 : 1.0) * r * std::sin(k));
    const double v = 0.5 * c.travel_speed_mm_s;
    move(out, MotionKind::Dip,
         {rim.x(), rim.y(), c.light.surface_z_mm - style.dipped_ratio * c.brush_length_mm}, v, 0,
         MotionAction::Travel);
    scrape(out, c, c.light, rim);
  }
  dip(out, c, plane, c.thick, c.thick.centre, style.dipped_ratio, style.dip_time_s);
  return out;
}

// What is unsafe about a motion ("" when nothing), its position included; the caller names it.
std::string motion_problem(const Motion& m, const Calibration& c, const PaperPlane& plane) {
  const Eigen::Vector2d xy = m.target.head<2>();
  std::ostringstream at;
  at << " at (" << m.target.x() << ", " << m.target.y() << ", " << m.target.z() << ")";
  const auto problem = [&](const std::string& what) { return at.str() + ": " + what; };
  if (!m.target.allFinite()) return problem("not a finite position");
  const IkResult ik = inverse_kinematics(m.target, c.arm, c.limits);
  if (!ik.joints) return problem("unreachable (" + ik.problem + ")");
  const auto in_stone = [&](const InkStone& s) {
    return (xy - s.centre).norm() <= s.radius_mm + 1e-6;
  };
  switch (m.kind) {
    case MotionKind::Draw:
    case MotionKind::Lower:
      if (!c.paper.contains(xy)) return problem("outside the paper");
      if (m.target.z() < plane.z(xy) - c.max_descent_mm - 1e-6)
        return problem("below the lowest allowed brush height");
      break;
    case MotionKind::Dip:
    case MotionKind::Scrape:
    case MotionKind::Dwell: {
      const InkStone* s = in_stone(c.light) ? &c.light : in_stone(c.thick) ? &c.thick : nullptr;
      if (!s) {
        if (m.kind == MotionKind::Dwell && c.paper.contains(xy)) break;
        return problem("outside the ink stones");
      }
      if (m.target.z() < s->surface_z_mm - c.brush_length_mm * kMaxDippedRatio - 1e-6)
        return problem("below the deepest allowed dip");
      break;
    }
    case MotionKind::Travel:
    case MotionKind::Lift:
      if (m.target.z() < safe_z(c, plane, xy) - 1e-6 && !c.paper.contains(xy))
        return problem("travel below the safe plane outside the paper");
      if (m.target.z() < plane.z(xy) - 1e-6) return problem("travel below the paper");
      break;
  }
  return "";
}

// The area a load lets the brush paint before its first bristle would run dry: the load's motions
// replayed on the brush model (dwells only; the moves in and out add a little ink).
double load_capacity(const StrokeStyle& st, const ProgramOptions& o) {
  const BrushModel model(o.ink, o.scrape_keep);
  BrushState b;
  const double lambda = st.dipped_ratio, t = st.dip_time_s;
  if (st.ink == InkStyle::NoutanGradient) {
    for (int n = 0; n < 4; ++n) {
      model.soak(b, InkStoneKind::Light, lambda, t);
      model.scrape(b);
    }
    model.soak(b, InkStoneKind::Thick, lambda, t);
  } else {
    model.soak(b, st.ink == InkStyle::NoutanLight ? InkStoneKind::Light : InkStoneKind::Thick,
               lambda, t);
    model.scrape(b);
  }
  return o.capacity_share * model.area_before_dry(b);
}

}  // namespace

std::vector<Motion> noutan_actions(const Calibration& c, const StrokeStyle& style) {
  std::vector<Motion> out = noutan_motions(c, fit_paper_plane(c.paper_probes), style);
  time_motions(out, c);
  return out;
}

void check_motion(const Motion& m, const Calibration& c, const std::string& what) {
  const std::string problem = motion_problem(m, c, fit_paper_plane(c.paper_probes));
  if (!problem.empty()) throw Error(what + problem);
}

std::vector<FittedStroke> fit_picked_strokes(const StrokeSet& set, const ProgramOptions& o) {
  std::vector<FittedStroke> fitted;
  for (const Stroke& s : set.strokes)
    if (s.picked)
      fitted.push_back({s.id, s.style, s.thickness, fit_stroke(s.shape, s.thickness, o.fit)});
  return fitted;
}

// Refuses, before sampling, a painting whose drawn length on the sheet would make the program
// unbounded (kMaxStrokeDrawnMm, kMaxProgramDrawnMm).
void check_drawn_length(const std::vector<FittedStroke>& fitted, double mm_per_px) {
  double total_mm = 0.0;
  for (const FittedStroke& f : fitted) {
    const double mm = arc_length(f.fit.spline) * mm_per_px;
    if (!(mm <= kMaxStrokeDrawnMm))
      throw Error("stroke " + std::to_string(f.id) + ": " + std::to_string(std::lround(mm)) +
                  " mm long on the sheet; a stroke may be at most " +
                  std::to_string(std::lround(kMaxStrokeDrawnMm)) + " mm");
    total_mm += mm;
  }
  if (!(total_mm <= kMaxProgramDrawnMm))
    throw Error("the picked strokes are " + std::to_string(std::lround(total_mm)) +
                " mm long in all on the sheet; a program may draw at most " +
                std::to_string(std::lround(kMaxProgramDrawnMm)) + " mm");
}

namespace {

// The widths of `p` outside the law's range (a small tolerance: the table's own ends are in it).
std::optional<WidthWarning> width_warning(const RobotPath& p, const WidthLaw& law) {
  constexpr double kTolerance = 0.01;  // mm
  WidthWarning w{p.id, 1e9, -1e9, 1e9, -1e9};
  for (const double t : p.width_mm) {
    if (t >= law.narrowest_mm() - kTolerance && t <= law.widest_mm() + kTolerance) continue;
    w.wanted_min_mm = std::min(w.wanted_min_mm, t);
    w.wanted_max_mm = std::max(w.wanted_max_mm, t);
    w.painted_min_mm = std::min(w.painted_min_mm, law.painted_width(t));
    w.painted_max_mm = std::max(w.painted_max_mm, law.painted_width(t));
  }
  if (w.wanted_max_mm < w.wanted_min_mm) return std::nullopt;
  return w;
}

}  // namespace

std::string describe(const WidthWarning& w, const WidthLaw& law) {
  const bool narrow = w.wanted_min_mm < law.narrowest_mm();
  std::string range = fixed_text(w.wanted_min_mm);
  if (w.wanted_max_mm > w.wanted_min_mm + 0.005)
    range.append("–").append(fixed_text(w.wanted_max_mm));
  std::string painted = fixed_text(w.painted_min_mm);
  if (w.painted_max_mm > w.painted_min_mm + 0.005)
    painted.append("–").append(fixed_text(w.painted_max_mm));
  return std::string("stroke ")
      .append(std::to_string(w.stroke_id))
      .append(": widths ")
      .append(range)
      .append(" mm are ")
      .append(narrow ? "narrower" : "wider")
      .append(!law.table.empty() ? " than the calibration measured ("
              : narrow ? " than the brush paints touching the paper by the calibration's line ("
                       : " than it paints at the deepest descent by the calibration's line (")
      .append(fixed_text(narrow ? law.narrowest_mm() : law.widest_mm()))
      .append(" mm): the arm paints them ")
      .append(painted)
      .append(" mm wide");
}

MappedStrokes map_to_robot(std::vector<FittedStroke> fitted, const Calibration& c,
                           const PaperPlane& plane, const ProgramOptions& o) {
  std::vector<Eigen::Vector2d> all;
  for (const FittedStroke& f : fitted)
    all.insert(all.end(), f.fit.samples.begin(), f.fit.samples.end());
  MappedStrokes mapped;
  mapped.map = o.image_width_px > 0 && o.image_height_px > 0
                   ? fit_frame_to_robot(program_frame(all, o.image_width_px, o.image_height_px), c)
                   : fit_image_to_robot(all, c);
  const ImageToRobot& map = mapped.map;
  check_drawn_length(fitted, map.s);
  const WidthLaw law = width_law(c);
  for (FittedStroke& f : fitted) {
    // Robot samples every sample_step_mm along the fitted curve: dense enough to follow it, sparse
    // enough that the controller's queue (which bounds its CP look-ahead) holds more than the
    // distance the arm needs to stop, so runs blend instead of stuttering.
    f.fit.samples = sample_by_arc_length(f.fit.spline, o.sample_step_mm / map.s);
    f.fit.thickness = stroke_thickness(static_cast<int>(f.fit.samples.size()), f.thickness);
    RobotPath p{f.id, f.style, {}, {}, {}, {}};
    for (std::size_t i = 0; i < f.fit.samples.size(); ++i) {
      const Eigen::Vector2d xy = map.map(f.fit.samples[i]);
      const double t_mm = map.s * f.fit.thickness[i];
      p.points.emplace_back(xy.x(), xy.y(), plane.z(xy) - law.descent_for(t_mm));
      p.width_mm.push_back(t_mm);
    }
    if (auto w = width_warning(p, law)) mapped.width_warnings.push_back(*w);
    mapped.paths.push_back(std::move(p));
  }
  return mapped;
}

PathOrder order_paths(const std::vector<RobotPath>& paths, const Calibration& c,
                      const ProgramOptions& o) {
  std::vector<StrokeEnds> ends;
  for (const RobotPath& p : paths)
    ends.push_back({p.points.front().head<2>(), p.points.back().head<2>()});
  const Eigen::Vector2d home = c.light.centre;
  const auto artist = artist_order(paths.size());
  const auto ordered = travel_order(ends, home, o.keep_direction);
  PathOrder r;
  r.travel_artist_mm = travel_length(ends, artist, home);
  r.travel_ordered_mm = travel_length(ends, ordered, home);
  r.order = o.artist_order ? artist : ordered;
  return r;
}

RobotPath lead_path(const RobotPath& p, const Calibration& c, const PaperPlane& plane) {
  if (c.lag.none() || p.points.size() < 2) return p;
  std::vector<Eigen::Vector2d> target;
  std::vector<double> descent;
  for (const Eigen::Vector3d& q : p.points) {
    target.push_back(q.head<2>());
    descent.push_back(plane.z(q.head<2>()) - q.z());
  }
  const CompensatedPath led = compensate_path(target, descent, c.lag);
  RobotPath out{p.id, p.style, {}, {}, {}, led.pivot};
  const PaperRect& r = c.paper;
  for (std::size_t k = 0; k < led.handle.size(); ++k) {
    // A lead past the paper's edge is cut back to it: the contact then falls a little short.
    const Eigen::Vector2d h(std::clamp(led.handle[k].x(), r.x_min, r.x_max),
                            std::clamp(led.handle[k].y(), r.y_min, r.y_max));
    out.points.emplace_back(h.x(), h.y(), plane.z(h) - led.descent[k]);
    out.width_mm.push_back(p.width_mm[led.source[k]]);
    out.contact.push_back(p.points[led.source[k]]);
  }
  return out;
}

namespace {

// A load of the brush for a stroke of style `st` (Eq. 4 for the gradient, one dip and a scrape
// otherwise), its motions tagged with the stroke.
void load_brush(std::vector<Motion>& out, const Calibration& c, const PaperPlane& plane,
                const StrokeStyle& st, std::uint64_t stroke) {
  const std::size_t before = out.size();
  if (st.ink == InkStyle::NoutanGradient) {
    const std::vector<Motion> noutan = noutan_motions(c, plane, st);
    out.insert(out.end(), noutan.begin(), noutan.end());
  } else {
    const InkStone& stone = st.ink == InkStyle::NoutanLight ? c.light : c.thick;
    dip(out, c, plane, stone, stone.centre, st.dipped_ratio, st.dip_time_s);
    scrape(out, c, stone, stone.centre + Eigen::Vector2d(0.0, -stone.radius_mm * 0.9));
  }
  for (std::size_t i = before; i < out.size(); ++i) out[i].stroke_id = stroke;
}

// A pivot at a sharp turn: the brush lifted just clear of the paper where the incoming run ended,
// carried low to the corner and set down on it, its hairs straight again.
void pivot(std::vector<Motion>& out, const Eigen::Vector3d& from, const Eigen::Vector3d& corner,
           const Calibration& c, const PaperPlane& plane, std::uint64_t stroke) {
  constexpr double kClearMm = 1.5;
  const double v = c.drawing_speed_mm_s;
  move(out, MotionKind::Lift, {from.x(), from.y(), plane.z(from.head<2>()) + kClearMm}, v, stroke,
       MotionAction::Pivot);
  move(out, MotionKind::Travel, {corner.x(), corner.y(), plane.z(corner.head<2>()) + kClearMm}, v,
       stroke, MotionAction::Pivot);
  move(out, MotionKind::Lower, corner, v, stroke, MotionAction::Pivot);
}

// One CP run of `p` from sample `i`: down, draw until the end or until the brush is spent
// (`painted` reaches `capacity`; never for Kasure), up. Returns the sample it stopped at.
std::size_t draw_run(InkedMotions& r, const RobotPath& p, std::size_t i, const Calibration& c,
                     const PaperPlane& plane, double capacity, double& painted) {
  std::vector<Motion>& out = r.motions;
  const double v = c.travel_speed_mm_s;
  const Eigen::Vector3d& first = p.contact.empty() ? p.points[i] : p.contact[i];
  move(out, MotionKind::Travel, {first.x(), first.y(), safe_z(c, plane, first.head<2>())}, v, p.id,
       MotionAction::Travel);
  move(out, MotionKind::Lower, first, v, p.id, MotionAction::Stroke);
  std::size_t j = i + 1;
  for (; j < p.points.size(); ++j) {
    if (!p.pivot.empty() && p.pivot[j]) {
      pivot(out, p.points[j - 1], p.points[j], c, plane, p.id);
      continue;
    }
    const double seg = (p.points[j].head<2>() - p.points[j - 1].head<2>()).norm();
    painted += 0.5 * (p.width_mm[j] + p.width_mm[j - 1]) * seg;
    r.drawn_mm += seg;
    move(out, MotionKind::Draw, p.points[j], c.drawing_speed_mm_s, p.id, MotionAction::Stroke);
    if (p.style.ink != InkStyle::Kasure && painted >= capacity && j + 1 < p.points.size())
      break;  // the brush is spent: re-dip and resume
  }
  const Eigen::Vector3d last = out.back().target;
  move(out, MotionKind::Lift, {last.x(), last.y(), safe_z(c, plane, last.head<2>())}, v, p.id,
       MotionAction::Lift);
  return j;
}

}  // namespace

InkedMotions ink_paths(const std::vector<RobotPath>& paths, const std::vector<OrderedStroke>& order,
                       const Calibration& c, const PaperPlane& plane, const ProgramOptions& o) {
  InkedMotions r;
  const Eigen::Vector2d home = c.light.centre;
  move(r.motions, MotionKind::Travel, {home.x(), home.y(), safe_z(c, plane, home)},
       c.travel_speed_mm_s, 0, MotionAction::Home);
  double painted = std::numeric_limits<double>::infinity();  // area painted since the last dip
  for (const OrderedStroke& os : order) {
    RobotPath p = paths[os.index];
    if (os.reversed) {
      std::reverse(p.points.begin(), p.points.end());
      std::reverse(p.width_mm.begin(), p.width_mm.end());
    }
    if (o.compensate_lag) p = lead_path(p, c, plane);
    // What a load leaves in the brush (core/ink/brush_model.hpp, as the simulated arm computes it):
    // the brush is re-loaded before its first bristle would run dry. Kasure loads for every
    // stroke, the Noutans when the reservoir is spent.
    const double capacity = load_capacity(p.style, o);
    const auto load = [&] {
      load_brush(r.motions, c, plane, p.style, p.id);
      ++r.dips;
      painted = 0.0;
    };
    if (o.dip_every_stroke || p.style.ink == InkStyle::Kasure || painted >= capacity) load();
    for (std::size_t i = 0;;) {
      const std::size_t j = draw_run(r, p, i, c, plane, capacity, painted);
      if (j + 1 >= p.points.size()) break;
      load();
      const auto overlap = static_cast<std::size_t>(o.resume_overlap_samples);
      i = j > overlap ? j - overlap : 0;
    }
    ++r.strokes;
  }
  return r;
}

void time_motions(std::vector<Motion>& motions, const Calibration& c) {
  const double a = c.acceleration_mm_s2;
  double run = 0.0;  // the blended CP run so far
  for (std::size_t k = 0; k < motions.size(); ++k) {
    Motion& m = motions[k];
    const double d = k ? (m.target - motions[k - 1].target).norm() : 0.0;
    if (m.kind == MotionKind::Dwell) continue;  // its own duration
    if (m.kind != MotionKind::Draw) {
      m.duration_s = trapezoid(d, m.speed_mm_s, a).duration();
      continue;
    }
    run += d;
    const bool last_of_run = k + 1 == motions.size() || motions[k + 1].kind != MotionKind::Draw;
    m.duration_s = last_of_run ? trapezoid(run, m.speed_mm_s, a).duration() : 0.0;
    if (last_of_run) run = 0.0;
  }
}

void check_program(const std::vector<Motion>& motions, const Calibration& c,
                   const PaperPlane& plane) {
  for (std::size_t k = 0; k < motions.size(); ++k) {
    const std::string problem = motion_problem(motions[k], c, plane);
    if (problem.empty()) continue;
    std::ostringstream what;
    what << "motion " << k << " (" << enum_name(motions[k].kind);
    if (motions[k].stroke_id) what << ", stroke " << motions[k].stroke_id;
    what << ")";
    throw Error(what.str() + problem);
  }
}

RobotProgram plan_program(const StrokeSet& set, const Calibration& c, const ProgramOptions& o) {
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  MappedStrokes mapped = map_to_robot(fit_picked_strokes(set, o), c, plane, o);
  const PathOrder order = order_paths(mapped.paths, c, o);
  InkedMotions inked = ink_paths(mapped.paths, order.order, c, plane, o);
  time_motions(inked.motions, c);
  check_program(inked.motions, c, plane);  // all or nothing

  RobotProgram prog;
  prog.motions = std::move(inked.motions);
  prog.image_map = mapped.map;
  prog.width_warnings = std::move(mapped.width_warnings);
  ProgramSummary& s = prog.summary;
  s.strokes = inked.strokes;
  s.dips = inked.dips;
  s.drawn_mm = inked.drawn_mm;
  s.scale_mm_per_px = mapped.map.s;
  s.travel_artist_mm = order.travel_artist_mm;
  s.travel_ordered_mm = order.travel_ordered_mm;
  const std::vector<Motion>& out = prog.motions;
  for (std::size_t k = 1; k < out.size(); ++k)
    if (out[k].kind == MotionKind::Travel)
      s.travel_mm += (out[k].target - out[k - 1].target).norm();
  for (const Motion& m : out) s.time_s += m.duration_s;
  return prog;
}

}  // namespace suiboku
