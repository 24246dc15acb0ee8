#include "core/pipeline/project_program.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(ProjectProgram, PlansWithTheProjectsInkAndTheArtistsChoices) {
  Project p;
  p.painting.ink.c1 = 2.5f;
  p.painting.ink.bristles = 11;
  PlanChoices choices;
  choices.artist_order = true;
  choices.keep_direction = true;
  const ProgramOptions o = program_options(p, choices);
  EXPECT_TRUE(o.artist_order);
  EXPECT_TRUE(o.keep_direction);
  EXPECT_EQ(o.ink.c1, 2.5f);
  EXPECT_EQ(o.ink.bristles, 11);
  // Everything else is the planner's default.
  const ProgramOptions d;
  EXPECT_EQ(o.dip_every_stroke, d.dip_every_stroke);
  EXPECT_EQ(o.capacity_share, d.capacity_share);
  EXPECT_EQ(o.sample_step_mm, d.sample_step_mm);
  const ProgramOptions travel = program_options(p);
  EXPECT_FALSE(travel.artist_order);
  EXPECT_FALSE(travel.keep_direction);
}
