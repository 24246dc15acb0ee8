#include "dobot/sim_painter.hpp"

#include <algorithm>
#include <cmath>

#include "core/planning/robot_paper.hpp"

namespace suiboku::dobot {

SimPainter::SimPainter(const Calibration& c, const SimPainterOptions& o)
    : SimPainter(c, truth_from_calibration(c), o) {}

SimPainter::SimPainter(const Calibration& c, const BrushTruth& truth, const SimPainterOptions& o)
    : c_(c), o_(o), truth_(truth), plane_(truth.touch_plane()), model_(o.ink, o.scrape_keep) {}

void SimPainter::move(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double t0,
                      double t1) {
  const double length = (to - from).norm(), duration = std::max(t1 - t0, 0.0);
  const int n =
      std::max(1, static_cast<int>(std::ceil(std::max(length / o_.step_mm, duration / o_.step_s))));
  for (int i = 1; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    step(from + u * (to - from), duration / n);
  }
}

void SimPainter::step(const Eigen::Vector3d& p, double dt) {
  const Eigen::Vector2d xy = p.head<2>();
  // Ink stones.
  bool in_ink = false;
  for (const auto& [stone, kind] : {std::pair{&truth_.light, InkStoneKind::Light},
                                    std::pair{&truth_.thick, InkStoneKind::Thick}}) {
    if ((xy - stone->centre).norm() > stone->radius_mm || p.z() >= stone->surface_z_mm) continue;
    in_ink = true;
    const double lambda = std::min((stone->surface_z_mm - p.z()) / c_.brush_length_mm, 1.0);
    model_.soak(brush_, kind, lambda, dt);
    ink_exit_centre_ = stone->centre;
    ink_radius_ = stone->radius_mm;
  }
  if (in_ink_ && !in_ink && (xy - ink_exit_centre_).norm() >= 0.8 * ink_radius_) {
    model_.scrape(brush_);
    ++scrapes_;
  }
  in_ink_ = in_ink;
  // Paper.
  const double descent = plane_.z(xy) - p.z();
  if (descent < -1e-6 || !c_.paper.contains(xy)) {
    end_stroke();
    return;
  }
  const double width = truth_.width_at(std::max(descent, 0.0));
  const Eigen::Vector2f at = robot_to_paper_mm(contact(xy, std::max(descent, 0.0)), c_);
  if (!current_.centre_mm.empty()) {
    const float seg = (at - current_.centre_mm.back()).norm();
    model_.paint(brush_, 0.5 * (width + current_.width_mm.back()) * seg);
    if (seg < 1e-4f) {  // the brush pressing or lifting on one spot: keep the widest
      current_.width_mm.back() = std::max(current_.width_mm.back(), static_cast<float>(width));
      if (!truth_.lag.none()) {
        current_.tail_mm.pop_back();
        add_tail(current_.width_mm.back());
      }
      return;
    }
  }
  current_.centre_mm.push_back(at);
  current_.width_mm.push_back(static_cast<float>(width));
  current_.tone.push_back(model_.tone(brush_));
  current_.dryness.push_back(model_.dryness(brush_));
  if (!truth_.lag.none()) add_tail(width);
}

// The contact for the tool point at `xy`, `descent` below the touch plane, after this step.
Eigen::Vector2d SimPainter::contact(const Eigen::Vector2d& xy, double descent) {
  if (truth_.lag.none()) return xy;
  if (!on_paper_) {  // set down: the hairs straight under the handle
    on_paper_ = true;
    heading_known_ = false;
    trail_.setZero();
    last_xy_ = xy;
  }
  const double ds = (xy - last_xy_).norm();
  if (ds > 1e-9) {
    const Eigen::Vector2d t = (xy - last_xy_) / ds;
    const double lag = truth_.lag.lag_at(descent), sigma = truth_.lag.relax_ratio * lag;
    const Eigen::Vector2d settled = -lag * t;
    trail_ = sigma > 1e-9 ? settled + (trail_ - settled) * std::exp(-ds / sigma) : settled;
    heading_ = t;
    heading_known_ = true;
  }
  last_xy_ = xy;
  return xy + trail_;
}

// The droplet's tail of the newest sample (robot x, y → paper u, v swaps the axes), and of the
// samples before the first heading was known.
void SimPainter::add_tail(double width) {
  const double n = trail_.norm();
  Eigen::Vector2d dir = Eigen::Vector2d::Zero();
  if (n > 1e-6)
    dir = trail_ / n;
  else if (heading_known_)
    dir = -heading_;
  const Eigen::Vector2d robot = truth_.lag.droplet_tail * width * dir;
  current_.tail_mm.emplace_back(static_cast<float>(robot.y()), static_cast<float>(robot.x()));
  if (dir.isZero() || truth_.lag.droplet_tail <= 0.0) return;
  for (std::size_t i = current_.tail_mm.size() - 1; i-- > 0 && current_.tail_mm[i].isZero();) {
    const Eigen::Vector2d r = truth_.lag.droplet_tail * current_.width_mm[i] * dir;
    current_.tail_mm[i] = {static_cast<float>(r.y()), static_cast<float>(r.x())};
  }
}

void SimPainter::end_stroke() {
  on_paper_ = false;
  if (current_.centre_mm.empty()) return;
  current_.id = next_id_++;
  done_.push_back(std::move(current_));
  current_ = {};
}

std::vector<BrushStroke> SimPainter::strokes() const {
  std::vector<BrushStroke> out = done_;
  if (!current_.centre_mm.empty()) {
    out.push_back(current_);
    out.back().id = next_id_;
  }
  return out;
}

}  // namespace suiboku::dobot
