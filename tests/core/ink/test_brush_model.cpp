#include "core/ink/brush_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/planning/robot_program.hpp"
#include "tests/support/strokes.hpp"

using namespace suiboku;

TEST(BrushModel, AConstantDwellHoldsTheInkOfEquationsFiveAndSix) {
  const InkOptions o;
  const BrushModel model(o);
  for (const double lambda : {2.0 / 12, 4.0 / 12, 7.0 / 12})
    for (const double t : {0.5, 1.5, 3.0}) {
      BrushState b;
      // The same dwell in small steps: the dynamics integrate to the closed forms.
      for (int k = 0; k < 100; ++k) model.soak(b, InkStoneKind::Thick, lambda, t / 100);
      EXPECT_NEAR(b.held, lambda * (1.0 - std::exp(-o.c3 * t)), 1e-9);  // Eq. 6
      EXPECT_NEAR(b.thick, noutan_degree(static_cast<float>(lambda), static_cast<float>(t), o),
                  1e-6);  // Eq. 5
    }
}

TEST(BrushModel, ScrapingShedsPaintingSpendsAndTheBrushRunsDry) {
  const InkOptions o;
  const BrushModel model(o, 0.85);
  BrushState b;
  model.soak(b, InkStoneKind::Thick, 0.5, 2.0);
  const double held = b.held;
  model.scrape(b);
  EXPECT_NEAR(b.held, 0.85 * held, 1e-12);
  // The light stone washes thick ink out; the thick stone's tone is darker.
  BrushState light = b;
  model.soak(light, InkStoneKind::Light, 0.5, 2.0);
  EXPECT_LT(light.thick, 0.2 * b.thick);
  EXPECT_LT(model.tone(light), model.tone(b));
  // Painting: the thick ink at the tip is spent first, and D_kasure = c2·A/(2u) grows with the
  // area.
  const float tone0 = model.tone(b);
  model.paint(b, 100.0);
  EXPECT_LT(model.tone(b), tone0);
  EXPECT_NEAR(model.dryness(b), o.c2 * 100.0 / (2.0 * b.held), 1e-6);
  // The area before the first bristle runs dry is where D_kasure reaches the onset.
  const double left = model.area_before_dry(b);
  model.paint(b, left);
  EXPECT_NEAR(model.dryness(b), o.dry_onset, 1e-5);
  // A fresh dip refills the brush.
  model.soak(b, InkStoneKind::Thick, 0.5, 0.01);
  EXPECT_EQ(b.painted_mm2, 0.0);
}

TEST(BrushModel, ThePlannerRedipsBeforeTheBrushWouldRunDry) {
  // Noutan strokes are long enough to need several loads; replaying the plan's dips and painted
  // areas on the brush model, no bristle is ever dry while a Noutan stroke is painted.
  const Calibration c;
  const ProgramOptions options;
  for (const InkStyle ink : {InkStyle::NoutanGradient, InkStyle::NoutanThick}) {
    const RobotProgram p = plan_program(test::wavy_strokes(ink), c, options);
    const BrushModel model(options.ink, options.scrape_keep);
    const PaperPlane plane = fit_paper_plane(c.paper_probes);
    const DescentFit fit = fit_descent(c.descent_table);
    BrushState b;
    double worst = 0.0;
    for (std::size_t i = 1; i < p.motions.size(); ++i) {
      const Motion& m = p.motions[i];
      if (m.kind == MotionKind::Dwell) {
        const InkStone& s =
            (m.target.head<2>() - c.light.centre).norm() < c.light.radius_mm ? c.light : c.thick;
        model.soak(b, &s == &c.light ? InkStoneKind::Light : InkStoneKind::Thick,
                   (s.surface_z_mm - m.target.z()) / c.brush_length_mm, m.duration_s);
      } else if (m.kind == MotionKind::Scrape && p.motions[i - 1].kind != MotionKind::Scrape) {
        model.scrape(b);
      } else if (m.kind == MotionKind::Draw) {
        const Eigen::Vector3d& a = p.motions[i - 1].target;
        const auto width = [&](const Eigen::Vector3d& q) {
          return (plane.z(q.head<2>()) - q.z() - fit.b) / fit.w;
        };
        model.paint(b, 0.5 * (width(a) + width(m.target)) * (m.target - a).head<2>().norm());
        worst = std::max(worst, static_cast<double>(model.dryness(b)));
      }
    }
    EXPECT_GT(p.summary.dips, 2) << ink_style_name(ink);
    EXPECT_LT(worst, options.ink.dry_onset) << ink_style_name(ink);
  }
}
