#include "dobot/brush_experiments.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/base/polyline2d.hpp"
#include "core/experiments/turning_points.hpp"
#include "core/planning/image_to_robot.hpp"
#include "core/planning/robot_paper.hpp"
#include "core/planning/stroke_fit.hpp"
#include "core/robot/brush_lag.hpp"
#include "core/view/camera.hpp"
#include "dobot/sim_session.hpp"

namespace suiboku::dobot {
namespace {

constexpr std::array<std::string_view, 4> kCurveNames{"raw", "plain", "sdm", "led"};
constexpr double kArmMm = 5.0;
constexpr int kLineWidthPx = 3;  // the simplified drawing's one width, 2.5 px, in whole pixels

// The product's painting scale on this sheet: a default camera's image (1024²) planned onto the
// calibrated paper (core/planning/image_to_robot.hpp), as `plan` maps a project's strokes.
double painting_px_per_mm(const Calibration& c) {
  const Camera camera;
  PaintingFrame frame;
  frame.centre_px = 0.5 * Eigen::Vector2d(camera.width, camera.height);
  frame.half_extent_px = frame.centre_px;
  return 1.0 / fit_frame_to_robot(frame, c).s;
}

// The handle path of each curve in sheet millimetres (pivots: where the brush is set down anew):
// raw the extracted polyline itself, the others fitted to its pixels as `plan` fits a stroke's.
struct HandlePath {
  std::vector<Eigen::Vector2d> xy;
  std::vector<bool> pivot;
};

HandlePath handle_path(ExperimentCurve curve, const DrawnCurve& drawn, const BrushLag& lag,
                       double descent) {
  if (curve == ExperimentCurve::Raw) {
    HandlePath h{drawn.mm(), {}};
    h.pivot.assign(h.xy.size(), false);
    return h;
  }
  const StrokeFit fit = fit_stroke(drawn.px, Thickness{});
  std::vector<Eigen::Vector2d> samples = sample_by_arc_length(
      curve == ExperimentCurve::Plain ? fit.initial : fit.spline, drawn.px_per_mm);
  for (Eigen::Vector2d& p : samples) p = drawn.to_mm(p);
  if (curve != ExperimentCurve::Led) return {samples, std::vector<bool>(samples.size(), false)};
  const CompensatedPath led =
      compensate_path(samples, std::vector<double>(samples.size(), descent), lag);
  return {led.handle, led.pivot};
}

// The handle path painted at `descent` below the planner's touch plane, centred on the sheet
// (the curve's x along the robot's y), as the arm moves: down, along, pivots, up.
std::vector<BrushStroke> paint(const HandlePath& h, double descent, const Calibration& c,
                               const BrushTruth& truth, Eigen::Vector2d& centre_robot) {
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  centre_robot = {0.5 * (c.paper.x_min + c.paper.x_max), 0.5 * (c.paper.y_min + c.paper.y_max)};
  const auto at = [&](const Eigen::Vector2d& p, double down) {
    const Eigen::Vector2d xy = centre_robot + Eigen::Vector2d(p.y(), p.x());
    return Eigen::Vector3d(xy.x(), xy.y(), plane.z(xy) - down);
  };
  // Loaded first as a gradient stroke is (Eq. 4), so the brush has ink to paint with.
  std::vector<Motion> moves = noutan_actions(c, StrokeStyle{});
  const auto go = [&](MotionKind kind, const Eigen::Vector3d& to, double speed) {
    Motion m;
    m.kind = kind;
    m.target = to;
    m.speed_mm_s = speed;
    moves.push_back(m);
  };
  go(MotionKind::Travel, at(h.xy.front(), -c.safe_height_mm), c.travel_speed_mm_s);
  for (std::size_t i = 0; i < h.xy.size(); ++i) {
    if (i && h.pivot[i]) {
      go(MotionKind::Lift, at(h.xy[i - 1], -1.5), c.drawing_speed_mm_s);
      go(MotionKind::Travel, at(h.xy[i], -1.5), c.drawing_speed_mm_s);
    }
    go(i && !h.pivot[i] ? MotionKind::Draw : MotionKind::Lower, at(h.xy[i], descent),
       c.drawing_speed_mm_s);
  }
  go(MotionKind::Lift, at(h.xy.back(), -c.safe_height_mm), c.travel_speed_mm_s);
  time_motions(moves, c);
  return paint_trace(motions_trace(moves), c, truth);
}

std::vector<Eigen::Vector2d> centre_line(const std::vector<BrushStroke>& strokes) {
  std::vector<Eigen::Vector2d> out;
  for (const BrushStroke& s : strokes)
    for (const Eigen::Vector2f& p : s.centre_mm) out.push_back(p.cast<double>());
  return out;
}

}  // namespace

double ink_iou(const cv::Mat& a_bgr, const cv::Mat& b_bgr) {
  cv::Mat a, b;
  cv::cvtColor(a_bgr, a, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b_bgr, b, cv::COLOR_BGR2GRAY);
  std::vector<std::uint8_t> v(b.begin<std::uint8_t>(), b.end<std::uint8_t>());
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  const double threshold = 0.85 * v[v.size() / 2];
  const cv::Mat ia = a < threshold, ib = b < threshold;
  return cv::countNonZero(ia & ib) / std::max(1.0, double(cv::countNonZero(ia | ib)));
}

std::string_view experiment_curve_name(ExperimentCurve c) {
  return kCurveNames[static_cast<std::size_t>(c)];
}

std::vector<ExecutedCommand> motions_trace(const std::vector<Motion>& motions) {
  std::vector<ExecutedCommand> trace;
  double t = 0.0;
  for (std::size_t k = 1; k < motions.size(); ++k) {
    ExecutedCommand e;
    e.index = k;
    e.from = motions[k - 1].target;
    e.to = motions[k].target;
    e.start_s = t;
    // A blended CP run is timed on its last move: spread it at the drawing speed instead.
    const double d = (e.to - e.from).norm();
    t += std::max(motions[k].duration_s,
                  motions[k].speed_mm_s > 0.0 ? d / motions[k].speed_mm_s : 0.0);
    e.end_s = t;
    e.moved = true;
    trace.push_back(e);
  }
  return trace;
}

TurningPointExperiment turning_point_experiment(const Calibration& planner, const BrushTruth& truth,
                                                const std::vector<double>& descents) {
  const std::vector<Eigen::Vector2d> vertices = turning_point_curve();
  TurningPointExperiment e;
  e.raw = extract_drawn_curve(vertices, painting_px_per_mm(planner), kLineWidthPx);
  const DrawnCurve& drawn = e.raw;
  for (const Eigen::Vector2d& p : drawn.mm())
    e.raw_max_deviation_px =
        std::max(e.raw_max_deviation_px, distance_to_path(p, vertices) * drawn.px_per_mm);
  std::vector<ExperimentRow>& rows = e.rows;
  for (const ExperimentCurve curve :
       {ExperimentCurve::Raw, ExperimentCurve::Plain, ExperimentCurve::Sdm, ExperimentCurve::Led})
    for (const double descent : descents) {
      ExperimentRow row{curve, descent, {}, 0.0, {}};
      Eigen::Vector2d centre;
      row.painted =
          paint(handle_path(curve, drawn, planner.lag, descent), descent, planner, truth, centre);
      std::vector<Eigen::Vector2d> turning;
      for (std::size_t k = 1; k + 1 < vertices.size(); ++k) {
        const Eigen::Vector2d p = vertices[k];
        turning.push_back(
            robot_to_paper_mm(centre + Eigen::Vector2d(p.y(), p.x()), planner).cast<double>());
      }
      row.angles_deg = measured_angles_deg(centre_line(row.painted), turning, kArmMm);
      for (std::size_t k = 0; k < row.angles_deg.size(); ++k)
        row.mean_error_deg += std::abs(row.angles_deg[k] - kTurningAnglesDeg[k]) / 6.0;
      rows.push_back(std::move(row));
    }
  return e;
}

std::string experiment_tables(const TurningPointExperiment& e) {
  const std::vector<ExperimentRow>& rows = e.rows;
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "raw: the curve drawn " << kLineWidthPx
    << " px wide (not antialiased) at " << e.raw.px_per_mm
    << " px/mm and extracted by the vectorizer: " << e.raw.px.points.size()
    << " points, the farthest " << e.raw_max_deviation_px << " px from the curve\n";
  std::map<ExperimentCurve, std::pair<double, int>> total;
  for (const ExperimentCurve curve :
       {ExperimentCurve::Raw, ExperimentCurve::Plain, ExperimentCurve::Sdm, ExperimentCurve::Led}) {
    s << "\n"
      << experiment_curve_name(curve) << "\n\n| descent | 1 | 2 | 3 | 4 | 5 | 6 | average error |\n"
      << "|---:|---:|---:|---:|---:|---:|---:|---:|\n| curve |";
    for (const double a : kTurningAnglesDeg) s << " " << std::setprecision(0) << a << " |";
    s << " |\n";
    for (const ExperimentRow& r : rows) {
      if (r.curve != curve) continue;
      s << "| " << std::setprecision(1) << r.descent_mm << " mm |";
      for (const double a : r.angles_deg) s << " " << std::setprecision(1) << a << " |";
      s << " **" << std::setprecision(2) << r.mean_error_deg << "** |\n";
      total[curve].first += r.mean_error_deg;
      ++total[curve].second;
    }
  }
  s << "\naverage error:";
  for (const auto& [curve, t] : total)
    s << " " << experiment_curve_name(curve) << " " << std::setprecision(2)
      << t.first / std::max(t.second, 1) << "°";
  s << "\n";
  return s.str();
}

PaintedDeviation painted_deviation(
    const RobotProgram& program, const Calibration& planner, const BrushTruth& truth,
    const std::vector<std::pair<std::uint64_t, std::vector<Eigen::Vector2d>>>& planned) {
  PaintedDeviation d;
  d.painted = paint_trace(motions_trace(program.motions), planner, truth);
  std::map<std::uint64_t, std::vector<Eigen::Vector2d>> on_paper;
  for (const auto& [id, line] : planned)
    for (const Eigen::Vector2d& p : line)
      on_paper[id].push_back(robot_to_paper_mm(p, planner).cast<double>());
  // Both ways, each point to the nearest curve of the other side (the simulator's strokes carry
  // their own ids): painted → planned shows a line that strays, planned → painted one that falls
  // short of its ends.
  std::vector<std::vector<Eigen::Vector2d>> painted_lines;
  for (const BrushStroke& s : d.painted) {
    painted_lines.emplace_back();
    for (const Eigen::Vector2f& p : s.centre_mm) painted_lines.back().push_back(p.cast<double>());
  }
  std::vector<double> out, back;
  for (const auto& line : painted_lines)
    for (const Eigen::Vector2d& p : line) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [id, plan] : on_paper) best = std::min(best, distance_to_path(p, plan));
      out.push_back(best);
    }
  for (const auto& [id, plan] : on_paper)
    for (const Eigen::Vector2d& p : plan) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& line : painted_lines) best = std::min(best, distance_to_path(p, line));
      back.push_back(best);
    }
  if (out.empty() || back.empty()) return d;
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (const double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  d.painted_to_planned_mm = mean(out);
  d.planned_to_painted_mm = mean(back);
  d.mean_mm = 0.5 * (d.painted_to_planned_mm + d.planned_to_painted_mm);
  std::vector<double> all = out;
  all.insert(all.end(), back.begin(), back.end());
  std::sort(all.begin(), all.end());
  d.p95_mm = all[static_cast<std::size_t>(0.95 * static_cast<double>(all.size() - 1))];
  return d;
}

}  // namespace suiboku::dobot
