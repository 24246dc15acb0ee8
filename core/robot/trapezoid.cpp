#include "core/robot/trapezoid.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"

namespace suiboku {

TrapezoidProfile trapezoid(double distance, double v, double a) {
  if (!(distance >= 0.0) || !(v > 0.0) || !(a > 0.0) || !std::isfinite(distance))
    throw Error("a move needs a distance ≥ 0, a speed > 0 and an acceleration > 0");
  return {distance, v, a};
}

double TrapezoidProfile::peak_speed() const {
  return std::min(cruise_speed, std::sqrt(acceleration * distance));
}

double TrapezoidProfile::duration() const {
  if (distance <= 0.0) return 0.0;
  const double v = cruise_speed, a = acceleration;
  return distance >= v * v / a ? distance / v + v / a : 2.0 * std::sqrt(distance / a);
}

double TrapezoidProfile::position(double t) const {
  const double total = duration(), vp = peak_speed(), a = acceleration;
  t = std::clamp(t, 0.0, total);
  const double ta = vp / a;  // time spent accelerating (and decelerating)
  if (t <= ta) return 0.5 * a * t * t;
  if (t <= total - ta) return 0.5 * a * ta * ta + vp * (t - ta);
  const double left = total - t;
  return distance - 0.5 * a * left * left;
}

}  // namespace suiboku
