#include "core/calibration/probe_fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/base/error.hpp"
#include "core/base/fixed_text.hpp"

namespace suiboku {
namespace {

std::string corner_name(std::size_t i) {
  return "paper corner " + std::to_string(i + 1);
}

}  // namespace

ProbedPlane fit_probed_plane(const std::vector<Eigen::Vector3d>& corners, const ProbeLimits& l) {
  if (corners.size() < 3)
    throw Error("the paper needs at least 3 corner probes (got " + std::to_string(corners.size()) +
                ")");
  ProbedPlane r;
  try {
    r.plane = fit_paper_plane(corners);
  } catch (const Error& e) {
    throw Error("paper corners: " + std::string(e.what()));
  }
  // Each corner against the plane of the others (with three, against the plane itself); the one
  // farthest off is named.
  double worst = 0.0;
  std::size_t worst_i = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    PaperPlane others = r.plane;
    if (corners.size() > 3) {
      std::vector<Eigen::Vector3d> rest = corners;
      rest.erase(rest.begin() + static_cast<long>(i));
      try {
        others = fit_paper_plane(rest);
      } catch (const Error&) {
        continue;  // the others on a line: this one decides the plane
      }
    }
    const double off = std::abs(corners[i].z() - others.z(corners[i].head<2>()));
    if (off > worst) {
      worst = off;
      worst_i = i;
    }
    r.max_residual_mm =
        std::max(r.max_residual_mm, std::abs(corners[i].z() - r.plane.z(corners[i].head<2>())));
  }
  if (worst > l.max_residual_mm)
    throw Error(corner_name(worst_i) + " is " + fixed_text(worst) +
                " mm off the plane of the others (at " + "most " + fixed_text(l.max_residual_mm) +
                "): the probes are not on one plane — probe it " + "again");
  r.tilt_deg = std::atan(std::hypot(r.plane.a, r.plane.b)) * 180.0 / M_PI;
  if (r.tilt_deg > l.max_tilt_deg)
    throw Error("paper corners: the plane through them tilts " + fixed_text(r.tilt_deg) +
                "° (at most " + fixed_text(l.max_tilt_deg) +
                "°): level the table, or probe the corners again");
  return r;
}

PaperRect probed_paper_rect(const std::vector<Eigen::Vector3d>& corners) {
  PaperRect r{1e300, -1e300, 1e300, -1e300};
  for (const Eigen::Vector3d& q : corners)
    r = {std::min(r.x_min, q.x()), std::max(r.x_max, q.x()), std::min(r.y_min, q.y()),
         std::max(r.y_max, q.y())};
  return r;
}

Calibration calibration_from_probes(const Calibration& base, const Probes& p,
                                    const ProbeLimits& l) {
  Calibration c = base;
  if (!p.corners.empty()) {
    const ProbedPlane fit = fit_probed_plane(p.corners, l);
    PaperPlane plane = fit.plane;
    if (p.tip) {
      const double jump = p.tip->z() - plane.z(p.tip->head<2>());
      if (std::abs(jump) > l.max_tip_jump_mm)
        throw Error("tip touch: " + fixed_text(std::abs(jump)) +
                    " mm from the plane the corners give (at "
                    "most " +
                    fixed_text(l.max_tip_jump_mm) + "): was the tip on the paper?");
      plane.c += jump;
    }
    c.paper_probes.clear();
    for (const Eigen::Vector3d& q : p.corners)
      c.paper_probes.emplace_back(q.x(), q.y(), plane.z(q.head<2>()));
    c.paper = probed_paper_rect(p.corners);
    if (c.paper.x_max - c.paper.x_min < 20.0 || c.paper.y_max - c.paper.y_min < 20.0)
      throw Error("paper corners: they span less than 20 × 20 mm — probe the sheet's corners");
  } else if (p.tip) {
    PaperPlane plane = fit_paper_plane(c.paper_probes);
    const double jump = p.tip->z() - plane.z(p.tip->head<2>());
    if (std::abs(jump) > l.max_tip_jump_mm)
      throw Error("tip touch: " + fixed_text(std::abs(jump)) +
                  " mm from the calibrated paper plane");
    for (Eigen::Vector3d& q : c.paper_probes) q.z() += jump;
  }
  if (p.light) c.light = {p.light->head<2>(), c.light.radius_mm, p.light->z()};
  if (p.thick) c.thick = {p.thick->head<2>(), c.thick.radius_mm, p.thick->z()};
  try {
    return parse_calibration(calibration_to_json(c), "probes");
  } catch (const Error& e) {
    std::string why = e.what();
    for (const auto& [field, probe] : {std::pair{"light_ink", "the light ink stone probe"},
                                       {"thick_ink", "the thick ink stone probe"},
                                       {"paper_probes", "the paper corner probes"},
                                       {"paper_rect", "the paper corner probes"}})
      if (const auto k = why.find(field); k != std::string::npos)
        why.replace(k, std::string(field).size(), probe);
    throw Error(why);
  }
}

}  // namespace suiboku
