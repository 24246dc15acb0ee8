// plan_program's phases one by one (core/planning/robot_program.hpp): fit, map, order, ink, time,
// check — each against what it must do, computed here by another route.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.hpp"
#include "core/planning/robot_program.hpp"
#include "core/robot/descent_fit.hpp"
#include "core/robot/trapezoid.hpp"
#include "tests/support/strokes.hpp"

using namespace suiboku;

namespace {

struct Planned {
  Calibration c;
  PaperPlane plane = fit_paper_plane(c.paper_probes);
  ProgramOptions o;
};

}  // namespace

TEST(ProgramPhases, FitTakesThePickedStrokesInOrder) {
  StrokeSet set = test::wavy_strokes(InkStyle::NoutanThick, 4);
  set.strokes[1].picked = false;
  const std::vector<FittedStroke> f = fit_picked_strokes(set, {});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].id, set.strokes[0].id);
  EXPECT_EQ(f[1].id, set.strokes[2].id);
  const StrokeFit direct = fit_stroke(set.strokes[2].shape, set.strokes[2].thickness, {});
  EXPECT_EQ(f[1].fit.samples, direct.samples);
  EXPECT_EQ(f[1].thickness, set.strokes[2].thickness);
}

TEST(ProgramPhases, MapPutsTheSamplesOnThePaperAtTheirDescent) {
  const Planned p;
  const MappedStrokes m = map_to_robot(
      fit_picked_strokes(test::wavy_strokes(InkStyle::NoutanThick, 3), p.o), p.c, p.plane, p.o);
  ASSERT_EQ(m.paths.size(), 3u);
  const DescentFit d = fit_descent(p.c.descent_table);
  for (const RobotPath& path : m.paths) {
    ASSERT_EQ(path.points.size(), path.width_mm.size());
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const Eigen::Vector2d xy = path.points[i].head<2>();
      EXPECT_TRUE(p.c.paper.contains(xy));
      const double depth = std::clamp(d.descent_for(path.width_mm[i]), 0.0, p.c.max_descent_mm);
      EXPECT_NEAR(path.points[i].z(), p.plane.z(xy) - depth, 1e-9);
      if (i) {  // about sample_step_mm apart along the curve
        const double step = (path.points[i].head<2>() - path.points[i - 1].head<2>()).norm();
        EXPECT_LT(step, 1.5 * p.o.sample_step_mm);
      }
    }
  }
  EXPECT_GT(m.map.s, 0.0);
  EXPECT_THROW(map_to_robot({}, p.c, p.plane, p.o), Error);  // nothing picked
}

namespace {

// The width a saturating brush paints at `descent`: the table read the other way (descent →
// width), interpolated here on its own rather than through the planner's code.
double table_width(const std::vector<DescentSample>& t, double descent) {
  if (descent <= t.front().descent_mm) return t.front().width_mm;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (descent <= t[k].descent_mm) {
      const double f = (descent - t[k - 1].descent_mm) / (t[k].descent_mm - t[k - 1].descent_mm);
      return t[k - 1].width_mm + f * (t[k].width_mm - t[k - 1].width_mm);
    }
  return t.back().width_mm;
}

}  // namespace

TEST(ProgramPhases, MapPaintsByTheMonotoneTableWhenThereIsOne) {
  Planned p;
  // A brush that saturates: 1 mm more descent buys less and less width.
  p.c.monotone_table = {{1.0, 1.0}, {3.0, 3.0}, {6.0, 5.0}, {10.0, 6.0}, {16.0, 6.5}};
  const WidthLaw curve = width_law(p.c);
  for (const DescentSample& node : p.c.monotone_table)  // the nodes reproduce the table
    EXPECT_NEAR(curve.descent_for(node.width_mm), node.descent_mm, 1e-12);
  const MappedStrokes m = map_to_robot(
      fit_picked_strokes(test::wavy_strokes(InkStyle::NoutanThick, 3), p.o), p.c, p.plane, p.o);
  int inside = 0, clamped = 0;
  for (const RobotPath& path : m.paths)
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const Eigen::Vector2d xy = path.points[i].head<2>();
      const double depth = p.plane.z(xy) - path.points[i].z(), t = path.width_mm[i];
      if (t <= p.c.monotone_table.front().width_mm) {
        EXPECT_NEAR(depth, 1.0, 1e-9);
        ++clamped;
      } else if (t >= p.c.monotone_table.back().width_mm) {
        EXPECT_NEAR(depth, 16.0, 1e-9);
        ++clamped;
      } else {  // between the nodes: the depth paints the wanted width on that brush
        EXPECT_NEAR(table_width(p.c.monotone_table, depth), t, 1e-9);
        ++inside;
      }
    }
  EXPECT_GT(inside, 20);
  // The line would have painted those widths elsewhere: the table is what was used.
  const DescentFit line = fit_descent(p.c.descent_table);
  EXPECT_GT(std::abs(line.descent_for(6.0) - curve.descent_for(6.0)), 1.0);
  std::printf("samples between the table's nodes %d, clamped to its ends %d\n", inside, clamped);
}

TEST(ProgramPhases, ACalibrationWithoutATablePaintsByTheLineAsBefore) {
  const Planned p;
  ASSERT_TRUE(p.c.monotone_table.empty());
  const WidthLaw curve = width_law(p.c);
  const DescentFit line = fit_descent(p.c.descent_table);
  for (double t = 0.0; t < 20.0; t += 0.37)
    EXPECT_EQ(curve.descent_for(t), std::clamp(line.descent_for(t), 0.0, p.c.max_descent_mm));
}

TEST(ProgramPhases, OrderIsTheArtistsOrTheShorterTravel) {
  Planned p;
  const MappedStrokes m = map_to_robot(
      fit_picked_strokes(test::wavy_strokes(InkStyle::NoutanThick, 5), p.o), p.c, p.plane, p.o);
  const PathOrder travel = order_paths(m.paths, p.c, p.o);
  EXPECT_LE(travel.travel_ordered_mm, travel.travel_artist_mm);
  ASSERT_EQ(travel.order.size(), 5u);
  p.o.artist_order = true;
  const PathOrder artist = order_paths(m.paths, p.c, p.o);
  for (std::size_t k = 0; k < artist.order.size(); ++k) {
    EXPECT_EQ(artist.order[k].index, k);
    EXPECT_FALSE(artist.order[k].reversed);
  }
}

TEST(ProgramPhases, InkLoadsKasureBeforeEveryStrokeAndDrawsEverySample) {
  const Planned p;
  const MappedStrokes m = map_to_robot(
      fit_picked_strokes(test::wavy_strokes(InkStyle::Kasure, 3), p.o), p.c, p.plane, p.o);
  const InkedMotions ink = ink_paths(m.paths, artist_order(3), p.c, p.plane, p.o);
  EXPECT_EQ(ink.strokes, 3);
  EXPECT_EQ(ink.dips, 3);
  std::size_t draws = 0, samples = 0;
  for (const RobotPath& path : m.paths) samples += path.points.size() - 1;
  for (const Motion& mo : ink.motions) draws += mo.kind == MotionKind::Draw;
  EXPECT_EQ(draws, samples);  // Kasure never re-dips inside a stroke
  EXPECT_EQ(ink.motions.front().action, MotionAction::Home);
  for (const Motion& mo : ink.motions) {  // untimed: only the dwells carry a duration
    if (mo.kind != MotionKind::Dwell) {
      EXPECT_EQ(mo.duration_s, 0.0);
    }
  }
}

TEST(ProgramPhases, TimeIsATrapezoidPerMoveAndOnePerDrawRun) {
  const Calibration c;
  const double a = c.acceleration_mm_s2;
  std::vector<Motion> m(6);
  const MotionKind kinds[] = {MotionKind::Travel, MotionKind::Lower, MotionKind::Draw,
                              MotionKind::Draw,   MotionKind::Dwell, MotionKind::Lift};
  const double xs[] = {0, 10, 20, 50, 50, 50};
  for (std::size_t k = 0; k < m.size(); ++k) {
    m[k].kind = kinds[k];
    m[k].target = {xs[k], 0.0, 0.0};
    m[k].speed_mm_s = 40.0;
  }
  m[4].duration_s = 1.25;
  time_motions(m, c);
  EXPECT_EQ(m[0].duration_s, 0.0);  // the first move starts where it is
  EXPECT_DOUBLE_EQ(m[1].duration_s, trapezoid(10.0, 40.0, a).duration());
  EXPECT_EQ(m[2].duration_s, 0.0);  // inside the blended run
  EXPECT_DOUBLE_EQ(m[3].duration_s, trapezoid(40.0, 40.0, a).duration());
  EXPECT_EQ(m[4].duration_s, 1.25);  // a dwell keeps its own
  EXPECT_DOUBLE_EQ(m[5].duration_s, trapezoid(0.0, 40.0, a).duration());
}

TEST(ProgramPhases, CheckNamesTheFirstUnsafeMotion) {
  const Planned p;
  const MappedStrokes m = map_to_robot(
      fit_picked_strokes(test::wavy_strokes(InkStyle::NoutanThick, 2), p.o), p.c, p.plane, p.o);
  InkedMotions ink = ink_paths(m.paths, artist_order(2), p.c, p.plane, p.o);
  EXPECT_NO_THROW(check_program(ink.motions, p.c, p.plane));
  std::size_t k = 0;
  while (ink.motions[k].kind != MotionKind::Draw) ++k;
  ink.motions[k].target.z() -= 100.0;  // through the paper
  try {
    check_program(ink.motions, p.c, p.plane);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("motion " + std::to_string(k) + " (draw, stroke "), std::string::npos)
        << what;
    EXPECT_NE(what.find("below the lowest allowed brush height"), std::string::npos) << what;
  }
}

TEST(ProgramPhases, PlanProgramIsThePhasesInOrder) {
  const Planned p;
  const StrokeSet set = test::wavy_strokes(InkStyle::NoutanGradient, 4);
  const RobotProgram prog = plan_program(set, p.c, p.o);
  const MappedStrokes m = map_to_robot(fit_picked_strokes(set, p.o), p.c, p.plane, p.o);
  const PathOrder order = order_paths(m.paths, p.c, p.o);
  InkedMotions ink = ink_paths(m.paths, order.order, p.c, p.plane, p.o);
  time_motions(ink.motions, p.c);
  ASSERT_EQ(prog.motions.size(), ink.motions.size());
  double time = 0.0;
  for (std::size_t k = 0; k < ink.motions.size(); ++k) {
    EXPECT_EQ(prog.motions[k].target, ink.motions[k].target);
    EXPECT_EQ(prog.motions[k].duration_s, ink.motions[k].duration_s);
    time += ink.motions[k].duration_s;
  }
  EXPECT_DOUBLE_EQ(prog.summary.time_s, time);
  EXPECT_EQ(prog.summary.dips, ink.dips);
  EXPECT_EQ(prog.summary.travel_ordered_mm, order.travel_ordered_mm);
}
