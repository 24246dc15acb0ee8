#include "core/robot/robot_program.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/base/error.hpp"
#include "core/ink/brush_model.hpp"
#include "core/robot/stroke_order.hpp"
#include "core/robot/trapezoid.hpp"
#include "core/robot/image_to_robot.hpp"
#include "core/strokes/thickness.hpp"

namespace suiboku {
namespace {

constexpr std::array<std::string_view, 7> kKinds{"travel", "lower",  "draw", "lift",
                                                 "dip",    "scrape", "dwell"};

// Appends a straight move to `target`, timed by the trapezoid at `speed`.
void move(std::vector<Motion>& out, MotionKind kind, const Eigen::Vector3d& target, double speed,
          double accel, std::uint64_t stroke, const char* action) {
  const Eigen::Vector3d from = out.empty() ? target : out.back().target;
  Motion m;
  m.kind = kind;
  m.target = target;
  m.speed_mm_s = speed;
  m.duration_s = trapezoid((target - from).norm(), speed, accel).duration();
  m.stroke_id = stroke;
  m.action = action;
  out.push_back(m);
}

void dwell(std::vector<Motion>& out, double seconds, const char* action) {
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
  const double v = c.travel_speed_mm_s, a = c.acceleration_mm_s2;
  move(out, MotionKind::Travel, {at.x(), at.y(), high}, v, a, 0, "A_tran");
  move(out, MotionKind::Dip, {at.x(), at.y(), stone.surface_z_mm - lambda * c.brush_length_mm}, v,
       a, 0, "A_dip");
  dwell(out, seconds, "A_dip");
}

// A_scrape: from inside the stone at its surface, drag over the rim point and out, rising.
void scrape(std::vector<Motion>& out, const Calibration& c, const InkStone& stone,
            const Eigen::Vector2d& rim) {
  const double v = 0.5 * c.travel_speed_mm_s, a = c.acceleration_mm_s2;
  move(out, MotionKind::Scrape, {rim.x(), rim.y(), stone.surface_z_mm}, v, a, 0, "A_scrape");
  const Eigen::Vector2d out_dir = (rim - stone.centre).normalized();
  const Eigen::Vector2d beyond = stone.centre + out_dir * stone.radius_mm * 0.98;
  move(out, MotionKind::Scrape, {beyond.x(), beyond.y(), stone.surface_z_mm + 3.0}, v, a, 0,
       "A_scrape");
}

}  // namespace

std::string_view motion_kind_name(MotionKind k) {
  return kKinds[static_cast<std::size_t>(k)];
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
         {rim.x(), rim.y(), c.light.surface_z_mm - style.dipped_ratio * c.brush_length_mm}, v,
         c.acceleration_mm_s2, 0, "A_tran");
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
  return noutan_motions(c, fit_paper_plane(c.paper_probes), style);
}

void check_motion(const Motion& m, const Calibration& c, const std::string& what) {
  const std::string problem = motion_problem(m, c, fit_paper_plane(c.paper_probes));
  if (!problem.empty()) throw Error(what + problem);
}

RobotProgram plan_program(const StrokeSet& set, const Calibration& c, const ProgramOptions& o) {
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  const DescentFit fit = fit_descent(c.descent_table);
  // Fit every picked stroke (image pixels) first; the map fits the painting's frame.
  struct Item {
    const Stroke* stroke;
    StrokeFit fit;
  };
  std::vector<Item> items;
  for (const Stroke& s : set.strokes) {
    if (!s.picked) continue;
    items.push_back({&s, fit_stroke(s.shape, s.thickness, o.fit)});
  }
  const ImageToRobot map = fit_frame_to_robot(program_frame(set, o), c);
  // Robot samples every sample_step_mm along each fitted curve: dense enough to follow it, sparse
  // enough that the controller's queue (which bounds its CP look-ahead) holds more than the
  // distance the arm needs to stop, so runs blend instead of stuttering.
  for (Item& it : items) {
    it.fit.samples = sample_by_arc_length(it.fit.spline, o.sample_step_mm / map.s);
    it.fit.thickness =
        stroke_thickness(static_cast<int>(it.fit.samples.size()), it.stroke->thickness);
  }
  struct Path {
    std::uint64_t id;
    StrokeStyle style;
    std::vector<Eigen::Vector3d> points;
    std::vector<double> width_mm;
  };
  std::vector<Path> paths;
  std::vector<StrokeEnds> ends;
  for (const Item& it : items) {
    Path p{it.stroke->id, it.stroke->style, {}, {}};
    for (std::size_t i = 0; i < it.fit.samples.size(); ++i) {
      const Eigen::Vector2d xy = map.map(it.fit.samples[i]);
      const double t_mm = map.s * it.fit.thickness[i];
      const double descent = std::clamp(fit.descent_for(t_mm), 0.0, c.max_descent_mm);
      p.points.emplace_back(xy.x(), xy.y(), plane.z(xy) - descent);
      p.width_mm.push_back(t_mm);
    }
    ends.push_back({p.points.front().head<2>(), p.points.back().head<2>()});
    paths.push_back(std::move(p));
  }
  const Eigen::Vector2d home = c.light.centre;
  const auto artist = artist_order(paths.size());
  const auto ordered = travel_order(ends, home, o.keep_direction);
  RobotProgram prog;
  prog.image_map = map;
  prog.summary.scale_mm_per_px = map.s;
  prog.summary.travel_artist_mm = travel_length(ends, artist, home);
  prog.summary.travel_ordered_mm = travel_length(ends, ordered, home);
  const auto& order = o.artist_order ? artist : ordered;

  const double v = c.travel_speed_mm_s, a = c.acceleration_mm_s2, vd = c.drawing_speed_mm_s;
  std::vector<Motion>& out = prog.motions;
  move(out, MotionKind::Travel, {home.x(), home.y(), safe_z(c, plane, home)}, v, a, 0, "home");
  double painted = std::numeric_limits<double>::infinity();  // area painted since the last dip
  for (const OrderedStroke& os : order) {
    Path p = paths[os.index];
    if (os.reversed)
      std::reverse(p.points.begin(), p.points.end()),
          std::reverse(p.width_mm.begin(), p.width_mm.end());
    const StrokeStyle& st = p.style;
    // What a load leaves in the brush (core/ink/brush_model.hpp, as the simulated arm computes it):
    // the brush is re-loaded before its first bristle would run dry.
    const double capacity = load_capacity(st, o);
    const auto load = [&] {
      const std::size_t before = out.size();
      if (st.ink == InkStyle::NoutanGradient) {
        for (Motion m : noutan_motions(c, plane, st)) {
          m.duration_s =
              m.kind == MotionKind::Dwell
                  ? m.duration_s
                  : trapezoid((m.target - out.back().target).norm(), m.speed_mm_s, a).duration();
          out.push_back(m);
        }
      } else {
        const InkStone& stone = st.ink == InkStyle::NoutanLight ? c.light : c.thick;
        dip(out, c, plane, stone, stone.centre, st.dipped_ratio, st.dip_time_s);
        scrape(out, c, stone, stone.centre + Eigen::Vector2d(0.0, -stone.radius_mm * 0.9));
      }
      for (std::size_t i = before; i < out.size(); ++i) out[i].stroke_id = p.id;
      ++prog.summary.dips;
    };
    // Kasure loads for every stroke, the Noutans when the reservoir is spent.
    if (o.dip_every_stroke || st.ink == InkStyle::Kasure || painted >= capacity) {
      load();
      painted = 0.0;
    }
    std::size_t i = 0;
    while (i < p.points.size()) {
      const Eigen::Vector3d& first = p.points[i];
      move(out, MotionKind::Travel, {first.x(), first.y(), safe_z(c, plane, first.head<2>())}, v, a,
           p.id, "A_tran");
      move(out, MotionKind::Lower, first, v, a, p.id, "stroke");
      std::size_t j = i + 1;
      for (; j < p.points.size(); ++j) {
        const double seg = (p.points[j].head<2>() - p.points[j - 1].head<2>()).norm();
        painted += 0.5 * (p.width_mm[j] + p.width_mm[j - 1]) * seg;
        prog.summary.drawn_mm += seg;
        Motion m;
        m.kind = MotionKind::Draw;
        m.target = p.points[j];
        m.speed_mm_s = vd;
        m.duration_s = 0.0;  // the run is timed as one blended move below
        m.stroke_id = p.id;
        m.action = "stroke";
        out.push_back(m);
        if (st.ink != InkStyle::Kasure && painted >= capacity && j + 1 < p.points.size())
          break;  // the brush is spent: re-dip and resume
      }
      // The blended CP run: one trapezoid over its length.
      double run = 0.0;
      for (std::size_t k = i + 1; k <= std::min(j, p.points.size() - 1); ++k)
        run += (p.points[k] - p.points[k - 1]).norm();
      out.back().duration_s = trapezoid(run, vd, a).duration();
      const Eigen::Vector3d last = out.back().target;
      move(out, MotionKind::Lift, {last.x(), last.y(), safe_z(c, plane, last.head<2>())}, v, a,
           p.id, "lift");
      if (j + 1 >= p.points.size()) break;
      load();
      painted = 0.0;
      i = j > static_cast<std::size_t>(o.resume_overlap_samples)
              ? j - static_cast<std::size_t>(o.resume_overlap_samples)
              : 0;
    }
    ++prog.summary.strokes;
  }
  // Safety: all or nothing.
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::string problem = motion_problem(out[k], c, plane);
    if (problem.empty()) continue;
    std::ostringstream what;
    what << "motion " << k << " (" << motion_kind_name(out[k].kind);
    if (out[k].stroke_id) what << ", stroke " << out[k].stroke_id;
    what << ")";
    throw Error(what.str() + problem);
  }
  for (std::size_t k = 1; k < out.size(); ++k)
    if (out[k].kind == MotionKind::Travel)
      prog.summary.travel_mm += (out[k].target - out[k - 1].target).norm();
  for (const Motion& m : out) prog.summary.time_s += m.duration_s;
  return prog;
}

}  // namespace suiboku
