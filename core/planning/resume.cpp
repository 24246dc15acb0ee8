#include "core/planning/resume.hpp"

#include <algorithm>

#include "core/base/error.hpp"
#include "core/robot/trapezoid.hpp"

namespace suiboku {
namespace {

bool is_load(const std::vector<Motion>& m, std::size_t i) {
  const MotionKind k = m[i].kind;
  if (k == MotionKind::Dip || k == MotionKind::Scrape || k == MotionKind::Dwell) return true;
  return k == MotionKind::Travel && i + 1 < m.size() && m[i + 1].kind == MotionKind::Dip;
}

// The last load block starting before `limit`: [first, last).
std::pair<std::size_t, std::size_t> governing_load(const std::vector<Motion>& m,
                                                   std::size_t limit) {
  std::size_t end = std::min(limit, m.size());
  while (end > 0 && !is_load(m, end - 1)) --end;
  if (end == 0) return {0, 0};
  std::size_t first = end;
  while (first > 0 && is_load(m, first - 1)) --first;
  // A load cut short at `limit` is redone whole.
  while (end < m.size() && is_load(m, end)) ++end;
  return {first, end};
}

}  // namespace

void retime(RobotProgram& p, const Calibration& c) {
  const double a = c.acceleration_mm_s2;
  double total = 0.0, run = 0.0;
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    Motion& m = p.motions[i];
    const Eigen::Vector3d from = i ? p.motions[i - 1].target : m.target;
    const double dist = (m.target - from).norm();
    if (m.kind == MotionKind::Draw) {
      run += dist;
      const bool last = i + 1 == p.motions.size() || p.motions[i + 1].kind != MotionKind::Draw;
      m.duration_s = last ? trapezoid(run, m.speed_mm_s, a).duration() : 0.0;
      if (last) run = 0.0;
    } else if (m.kind != MotionKind::Dwell) {
      m.duration_s = trapezoid(dist, m.speed_mm_s, a).duration();
    }
    total += m.duration_s;
  }
  p.summary.time_s = total;
}

std::vector<bool> stroke_ends(const RobotProgram& p) {
  std::vector<bool> ends(p.motions.size(), false);
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    const std::uint64_t id = p.motions[i].stroke_id;
    ends[i] = id != 0 && (i + 1 == p.motions.size() || p.motions[i + 1].stroke_id != id);
  }
  return ends;
}

namespace {

void add(ResumedProgram& out, Motion mo, long origin) {
  out.program.motions.push_back(std::move(mo));
  out.origin.push_back(origin);
}

// A run cut short: reload as the run was loaded, travel above its last drawn point, lower onto
// it and go on from `next`.
void rejoin_run(const std::vector<Motion>& m, std::size_t next, const Motion& lift, double safe,
                ResumedProgram& out) {
  const auto [l0, l1] = governing_load(m, next);
  for (std::size_t i = l0; i < l1; ++i) add(out, m[i], -1);
  const Eigen::Vector3d& last = m[next - 1].target;  // the last point drawn
  Motion above = lift;
  above.kind = MotionKind::Travel;
  above.target = {last.x(), last.y(), safe};
  above.action = MotionAction::Travel;
  add(out, above, -1);
  Motion lower = above;
  lower.kind = MotionKind::Lower;
  lower.target = last;
  lower.action = MotionAction::Stroke;
  add(out, lower, -1);
}

// Back to the start of the piece `next` lies in: just after the previous lift or run; reloads
// first unless the piece loads the brush itself. Returns where the piece starts.
std::size_t rejoin_piece(const std::vector<Motion>& m, std::size_t next, ResumedProgram& out) {
  std::size_t from = next;
  while (from > 1 && m[from - 1].kind != MotionKind::Lift && m[from - 1].kind != MotionKind::Draw)
    --from;
  bool has_load = false;
  for (std::size_t i = from; i < m.size() && m[i].kind != MotionKind::Lower; ++i)
    has_load |= is_load(m, i);
  if (!has_load) {
    const auto [l0, l1] = governing_load(m, from);
    for (std::size_t i = l0; i < l1; ++i) add(out, m[i], -1);
  }
  return from;
}

void check_resumed(const std::vector<Motion>& r, const Calibration& c) {
  for (std::size_t i = 0; i < r.size(); ++i)
    check_motion(
        r[i], c,
        "resumed motion " + std::to_string(i) + " (" + std::string(enum_name(r[i].kind)) + ")");
}

}  // namespace

ResumedProgram resume_program(const RobotProgram& p, std::size_t done,
                              const Eigen::Vector3d& arm_at, const Calibration& c) {
  const std::vector<Motion>& m = p.motions;
  ResumedProgram out;
  out.program.image_map = p.image_map;
  out.program.summary = p.summary;
  if (done == 0) {
    out.program = p;
    for (std::size_t i = 0; i < m.size(); ++i) out.origin.push_back(static_cast<long>(i));
    return out;
  }
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  const double safe =
      std::max(plane.z(arm_at.head<2>()), std::max(c.light.surface_z_mm, c.thick.surface_z_mm)) +
      c.safe_height_mm;
  Motion lift;
  lift.kind = MotionKind::Lift;
  lift.target = {arm_at.x(), arm_at.y(), std::max(arm_at.z(), safe)};
  lift.speed_mm_s = c.travel_speed_mm_s;
  lift.action = MotionAction::ResumeLift;
  add(out, lift, -1);
  std::size_t next = std::min(done, m.size());
  while (next < m.size() && m[next].kind == MotionKind::Lift) ++next;  // lifted already
  if (next < m.size()) {
    lift.stroke_id = m[next].stroke_id;
    out.program.motions.front().stroke_id = m[next].stroke_id;
    std::size_t from = next;
    if (m[next].kind == MotionKind::Draw)
      rejoin_run(m, next, lift, safe, out);
    else
      from = rejoin_piece(m, next, out);
    for (std::size_t i = from; i < m.size(); ++i) add(out, m[i], static_cast<long>(i));
  }
  retime(out.program, c);
  check_resumed(out.program.motions, c);
  return out;
}

}  // namespace suiboku
