#include "core/calibration/probe_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.hpp"

using namespace suiboku;

namespace {

std::vector<Eigen::Vector3d> corners_on(double tilt_x_deg, double z0) {
  const double a = std::tan(tilt_x_deg * M_PI / 180.0);
  std::vector<Eigen::Vector3d> c;
  for (const auto& [x, y] : {std::pair{180.0, -60.0}, {280.0, -60.0}, {280.0, 60.0}, {180.0, 60.0}})
    c.emplace_back(x, y, z0 + a * (x - 230.0));
  return c;
}

std::string refusal(const Probes& p) {
  try {
    calibration_from_probes(Calibration{}, p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ProbeFit, TiltedPaperAndTheTipTouchMakeTheCalibration) {
  Probes p;
  p.corners = corners_on(1.0, -18.0);
  p.tip = Eigen::Vector3d(230.0, 0.0, -17.0);  // the tip touches 1 mm higher than the corners say
  p.thick = Eigen::Vector3d(250.0, 105.0, -12.0);
  const ProbedPlane fit = fit_probed_plane(p.corners);
  EXPECT_NEAR(fit.tilt_deg, 1.0, 1e-9);
  EXPECT_NEAR(fit.max_residual_mm, 0.0, 1e-9);
  const Calibration c = calibration_from_probes(Calibration{}, p);
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  EXPECT_NEAR(plane.z({230.0, 0.0}), -17.0, 1e-9);
  EXPECT_NEAR(plane.z({280.0, 0.0}) - plane.z({180.0, 0.0}), 100.0 * std::tan(M_PI / 180), 1e-9);
  EXPECT_DOUBLE_EQ(c.paper.x_min, 180.0);
  EXPECT_DOUBLE_EQ(c.paper.y_max, 60.0);
  EXPECT_NEAR(c.thick.surface_z_mm, -12.0, 1e-12);
  EXPECT_NEAR(c.thick.centre.y(), 105.0, 1e-12);
  EXPECT_EQ(c.light.surface_z_mm, Calibration{}.light.surface_z_mm);  // not probed: kept
}

TEST(ProbeFit, RefusesImplausibleProbesNamingThem) {
  Probes off;
  off.corners = corners_on(0.0, -20.0);
  off.corners.push_back({230.0, 0.0, -23.0});  // a fifth, 3 mm below the others' plane
  EXPECT_NE(refusal(off).find("paper corner 5 is 3.00 mm off the plane"), std::string::npos)
      << refusal(off);
  Probes steep;
  steep.corners = corners_on(7.0, -20.0);
  EXPECT_NE(refusal(steep).find("tilts 7.00"), std::string::npos) << refusal(steep);
  Probes two;
  two.corners = {{180, -60, -20}, {280, -60, -20}};
  EXPECT_NE(refusal(two).find("at least 3 corner probes"), std::string::npos);
  Probes far_tip;
  far_tip.corners = corners_on(0.0, -20.0);
  far_tip.tip = Eigen::Vector3d(230, 0, -5);
  EXPECT_NE(refusal(far_tip).find("tip touch: 15.00 mm"), std::string::npos) << refusal(far_tip);
  Probes far_stone;
  far_stone.light = Eigen::Vector3d(400, 300, -15);
  EXPECT_NE(refusal(far_stone).find("the light ink stone probe"), std::string::npos)
      << refusal(far_stone);
}
