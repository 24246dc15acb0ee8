#include "core/planning/resume.hpp"

#include <gtest/gtest.h>

#include "tests/support/strokes.hpp"

using namespace suiboku;

namespace {

std::vector<Eigen::Vector3d> draws(const std::vector<Motion>& m, std::size_t from = 0,
                                   std::size_t to = SIZE_MAX) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = from; i < std::min(to, m.size()); ++i)
    if (m[i].kind == MotionKind::Draw) out.push_back(m[i].target);
  return out;
}

}  // namespace

TEST(Resume, EveryInterruptionPointLosesAndRepeatsNoDrawingMove) {
  const Calibration c;
  for (const InkStyle ink : {InkStyle::NoutanGradient, InkStyle::NoutanThick, InkStyle::Kasure}) {
    const RobotProgram p = plan_program(test::wavy_strokes(ink, 3), c);
    const std::vector<Eigen::Vector3d> all = draws(p.motions);
    for (std::size_t done = 1; done <= p.motions.size(); ++done) {
      // The arm stopped after motion done − 1 (on the paper, if that was a draw).
      const ResumedProgram r = resume_program(p, done, p.motions[done - 1].target, c);
      std::vector<Eigen::Vector3d> joined = draws(p.motions, 0, done);
      const auto rest = draws(r.program.motions);
      joined.insert(joined.end(), rest.begin(), rest.end());
      ASSERT_EQ(joined, all) << ink_style_name(ink) << ", done = " << done;
      ASSERT_EQ(r.origin.size(), r.program.motions.size());
      // It begins with a lift to the safe plane; origins are the motions they copy.
      ASSERT_FALSE(r.program.motions.empty());
      EXPECT_EQ(r.program.motions[0].kind, MotionKind::Lift);
      EXPECT_GE(r.program.motions[0].target.z(), c.paper_probes[0].z() + c.safe_height_mm - 1e-9);
      for (std::size_t i = 0; i < r.origin.size(); ++i)
        if (r.origin[i] >= 0) {
          ASSERT_GE(r.origin[i], static_cast<long>(done) - 40);  // nothing from long before
          EXPECT_EQ(r.program.motions[i].target,
                    p.motions[static_cast<std::size_t>(r.origin[i])].target);
        }
      // Drawing resumes only after ink actions: a dip comes before the first draw or lower.
      std::size_t first_paper = 0, first_dip = SIZE_MAX;
      for (std::size_t i = 0; i < r.program.motions.size(); ++i) {
        const MotionKind k = r.program.motions[i].kind;
        if (k == MotionKind::Dip && first_dip == SIZE_MAX) first_dip = i;
        if ((k == MotionKind::Lower || k == MotionKind::Draw) && !first_paper) first_paper = i;
      }
      if (first_paper) {
        EXPECT_LT(first_dip, first_paper) << "done = " << done;
      }
    }
  }
}

TEST(Resume, RetimeGivesThePlannersDurations) {
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 3), c);
  RobotProgram q = p;
  for (Motion& m : q.motions)
    if (m.kind != MotionKind::Dwell) m.duration_s = 0.0;
  retime(q, c);
  for (std::size_t i = 0; i < p.motions.size(); ++i)
    EXPECT_NEAR(q.motions[i].duration_s, p.motions[i].duration_s, 1e-9) << i;
  EXPECT_NEAR(q.summary.time_s, p.summary.time_s, 1e-6);
  // Stroke ends: the last motion of each stroke's contiguous block.
  const std::vector<bool> ends = stroke_ends(p);
  EXPECT_EQ(std::count(ends.begin(), ends.end(), true), 3);
  EXPECT_TRUE(ends.back());
  EXPECT_EQ(p.motions.back().kind, MotionKind::Lift);
}
