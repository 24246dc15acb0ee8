// The trapezoidal velocity profile of every move (paper §VII.C): constant acceleration a up to
// the cruise speed v, cruise, constant deceleration — or a triangle when the move is too short
// to reach v. The planner's time estimate and the simulated Dobot both use it, so the estimate
// and the execution agree.
//
//   d ≥ v²/a:  T = d/v + v/a          (accelerate v/a, cruise, decelerate v/a)
//   d <  v²/a: T = 2·sqrt(d/a)        (peak speed sqrt(a·d))
#pragma once

namespace suiboku {

struct TrapezoidProfile {
  double distance = 0.0, cruise_speed = 0.0, acceleration = 0.0;
  double duration() const;
  double peak_speed() const;
  // Distance covered after time t (0 ≤ t ≤ duration()).
  double position(double t) const;
};

TrapezoidProfile trapezoid(double distance, double cruise_speed, double acceleration);

}  // namespace suiboku
