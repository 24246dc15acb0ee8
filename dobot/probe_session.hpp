// Probing the calibration with the jogged arm, shared by `suiboku-cli calibrate probe`
// and the GUI's calibration wizard: fixed steps along x, y, z (mm) or r (degrees), a continuous jog
// (a held key), straight moves refused out of the arm's reach, homing, and the probes — where the
// tip is when the user says it is on a paper corner, touching the paper, or on an ink stone —
// made into a calibration (core/calibration/probe_fit.hpp). No Qt; every call waits for the arm.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/calibration/probe_fit.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/client.hpp"

namespace suiboku::dobot {

enum class ProbeKind { Corner, Tip, Light, Thick };

// The tip's descent step (0.5 mm) of the probing's "down until it touches".
inline constexpr double kTipStepMm = 0.5;

// What the probes say so far: the corners' plane (when ≥ 3), and the calibration they make.
struct ProbeReport {
  std::size_t corners = 0;
  std::optional<ProbedPlane> plane;  // from the corners alone
  double tip_at_centre_z_mm = 0.0;   // the probed touch plane at the paper's centre
};

class ProbeSession {
 public:
  ProbeSession(DobotClient& client, const Calibration& base) : client_(client), base_(base) {}
  Eigen::Vector3d at() { return client_.position(); }
  // Straight to `target`; Error (nothing moved) when it is out of the arm's reach.
  void go(const Eigen::Vector3d& target);
  // One fixed step: axis 0 x, 1 y, 2 z (mm), 3 r (degrees, by a timed jog of the servo).
  void step(int axis, double amount);
  // A continuous jog along the axis for `seconds`.
  void hold(int axis, bool plus, double seconds);
  // The arm's homing, to the paper's near edge at the safe height.
  void home();
  // Records where the tip is as a probe of `kind` and returns it.
  Eigen::Vector3d record(ProbeKind kind);
  const Probes& probes() const { return probes_; }
  Probes& probes() { return probes_; }
  const Calibration& base() const { return base_; }
  // The calibration the probes make; Error naming the probe when they are implausible.
  Calibration calibration() const { return calibration_from_probes(base_, probes_); }
  // Error like calibration() when they are implausible.
  ProbeReport report() const;

 private:
  DobotClient& client_;
  Calibration base_;
  Probes probes_;
};

// "x", "y", "z", "r" → 0 … 3; Error otherwise.
int probe_axis(const std::string& name);

}  // namespace suiboku::dobot
