#include "core/strokes/stroke_edits.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/pipeline/project.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

Polyline2D line(Eigen::Vector2f a, Eigen::Vector2f b, int n = 11) {
  Polyline2D p;
  for (int i = 0; i < n; ++i) p.points.push_back(a + (b - a) * (static_cast<float>(i) / (n - 1)));
  return p;
}

// Three vectorized strokes: two outside (picked), one inside.
StrokeSet sample_set() {
  const std::vector<Polyline2D> lines{line({10, 10}, {100, 10}), line({105, 12}, {200, 80}),
                                      line({50, 150}, {150, 150})};
  return make_strokes(lines, {Region::Outside, Region::Outside, Region::Inside},
                      DefaultPick::Outside);
}

// Applies, checks the result with `check`, reverts and checks the set is exactly as before; then
// re-applies and checks the result survives the project file unchanged.
template <typename Check>
void round_trip(const StrokeSet& before, const StrokeEdit& edit, Check check) {
  StrokeSet s = before;
  apply(s, edit);
  check(s);
  const StrokeSet after = s;
  revert(s, edit);
  EXPECT_EQ(s, before) << enum_name(edit.kind) << ": undo is not exact";
  apply(s, edit);
  EXPECT_EQ(s, after) << enum_name(edit.kind) << ": redo differs";

  const test::TempDir dir;
  Project p;
  p.mesh_path = dir.file("mesh.ply");
  p.mesh_sha256 = std::string(64, 'a');
  p.camera.width = 512;  // the strokes' image holds them all (core/strokes/stroke_bounds.hpp)
  p.camera.height = 512;
  p.strokes = after;
  p.polylines = {line({1, 2}, {3, 4})};
  const auto file = dir.file("p.suiboku");
  save_project(file, p);
  EXPECT_EQ(project_from_json(test::read_text(file), file).strokes, after) << enum_name(edit.kind);
}

}  // namespace

TEST(Strokes, DefaultPicksFollowTheRegion) {
  const StrokeSet s = sample_set();
  ASSERT_EQ(s.strokes.size(), 3u);
  EXPECT_TRUE(s.strokes[0].picked && s.strokes[1].picked);
  EXPECT_FALSE(s.strokes[2].picked);
  EXPECT_EQ(s.num_picked(), 2u);
  EXPECT_EQ(s.next_id, 4u);
  const std::vector<Polyline2D> two{line({0, 0}, {1, 1}), line({2, 2}, {3, 3})};
  EXPECT_EQ(make_strokes(two, {Region::Inside, Region::Outside}, DefaultPick::All).num_picked(),
            2u);
  EXPECT_EQ(make_strokes(two, {Region::Inside, Region::Outside}, DefaultPick::None).num_picked(),
            0u);
  // The paper's defaults.
  EXPECT_EQ(s.strokes[0].thickness.t_min, 4.0f);
  EXPECT_EQ(s.strokes[0].thickness.t_max, 25.0f);
}

TEST(StrokeEdits, MergeJoinsNearestEndsAndUndoRestoresExactly) {
  const StrokeSet before = sample_set();
  // Stroke 1 ends at (100, 10), stroke 2 starts at (105, 12): merged head to tail with a bridge.
  const StrokeEdit e = edit_merge(before, 1, 2);
  round_trip(before, e, [](const StrokeSet& s) {
    ASSERT_EQ(s.strokes.size(), 2u);
    const Stroke& m = s.strokes[0];
    EXPECT_EQ(m.id, 4u);
    EXPECT_TRUE(m.picked);
    EXPECT_EQ(m.region, Region::Outside);
    EXPECT_EQ(m.shape.points.front(), Eigen::Vector2f(10, 10));
    EXPECT_EQ(m.shape.points.back(), Eigen::Vector2f(200, 80));
    // The 5.4 px gap between (100, 10) and (105, 12) is bridged by 5 points at most 1 px apart.
    ASSERT_EQ(m.shape.points.size(), 11u + 5u + 11u);
    EXPECT_EQ(m.shape.points[10], Eigen::Vector2f(100, 10));
    EXPECT_EQ(m.shape.points[16], Eigen::Vector2f(105, 12));
    for (std::size_t i = 11; i <= 16; ++i)
      EXPECT_LE((m.shape.points[i] - m.shape.points[i - 1]).norm(), 1.0f);
    EXPECT_EQ(s.strokes[1].id, 3u);
  });
  // Reversed inputs: the second stroke's far end is nearest, so it is reversed.
  StrokeSet rev = before;
  std::reverse(rev.strokes[1].shape.points.begin(), rev.strokes[1].shape.points.end());
  StrokeSet merged = rev;
  apply(merged, edit_merge(rev, 2, 1));
  EXPECT_EQ(merged.strokes[0].shape.points.front(), Eigen::Vector2f(200, 80));
  EXPECT_EQ(merged.strokes[0].shape.points.back(), Eigen::Vector2f(10, 10));
  EXPECT_THROW(edit_merge(before, 1, 1), Error);
  EXPECT_THROW(edit_merge(before, 1, 99), Error);
}

TEST(StrokeEdits, PickUnpickDeleteInsertExtendThicknessStyleAllUndo) {
  const StrokeSet before = sample_set();
  // Pick by hit test: the inside stroke at (100, 150), within tolerance.
  EXPECT_EQ(hit_test(before, {100, 152}, 3), std::optional<std::uint64_t>(3));
  EXPECT_FALSE(hit_test(before, {100, 160}, 3).has_value());
  round_trip(before, edit_pick_at(before, {100, 152}, 3),
             [](const StrokeSet& s) { EXPECT_TRUE(s.find(3)->picked); });
  EXPECT_TRUE(edit_pick_at(before, {400, 400}, 3).empty());
  round_trip(before, edit_set_picked(before, {1, 2}, false),
             [](const StrokeSet& s) { EXPECT_EQ(s.num_picked(), 0u); });
  round_trip(before, edit_delete(before, {2, 1}), [](const StrokeSet& s) {
    ASSERT_EQ(s.strokes.size(), 1u);
    EXPECT_EQ(s.strokes[0].id, 3u);
  });
  round_trip(before, edit_insert(before, line({0, 200}, {50, 220}, 3)), [](const StrokeSet& s) {
    ASSERT_EQ(s.strokes.size(), 4u);
    EXPECT_EQ(s.strokes[3].id, 4u);
    EXPECT_TRUE(s.strokes[3].picked);
    EXPECT_EQ(s.strokes[3].origin, StrokeOrigin::Drawn);
    EXPECT_EQ(s.next_id, 5u);
  });
  round_trip(before, edit_extend(before, 3, {{160, 150}, {170, 152}}), [](const StrokeSet& s) {
    EXPECT_EQ(s.find(3)->shape.points.size(), 13u);
    EXPECT_EQ(s.find(3)->shape.points.back(), Eigen::Vector2f(170, 152));
  });
  round_trip(before, edit_extend(before, 3, {{40, 150}, {30, 149}}, false), [](const StrokeSet& s) {
    EXPECT_EQ(s.find(3)->shape.points.front(), Eigen::Vector2f(30, 149));
    EXPECT_EQ(s.find(3)->shape.points[1], Eigen::Vector2f(40, 150));
  });
  round_trip(before, edit_set_thickness(before, {1}, {2.0f, 12.0f}), [](const StrokeSet& s) {
    EXPECT_EQ(s.find(1)->thickness, (Thickness{2.0f, 12.0f}));
    EXPECT_EQ(s.find(2)->thickness, Thickness{});
  });
  const StrokeStyle kasure{InkStyle::Kasure, 2.0f / 12.0f, 0.5f};
  round_trip(before, edit_set_style(before, {2, 3}, kasure), [&](const StrokeSet& s) {
    EXPECT_EQ(s.find(2)->style, kasure);
    EXPECT_EQ(s.find(3)->style, kasure);
    EXPECT_EQ(s.find(1)->style, StrokeStyle{});
  });
  // Out of range or unknown: errors, no edit.
  EXPECT_THROW(edit_set_thickness(before, {1}, {30.0f, 4.0f}), Error);
  EXPECT_THROW(edit_set_thickness(before, {1}, {0.0f, 4.0f}), Error);
  EXPECT_THROW(edit_set_style(before, {1}, {InkStyle::Kasure, 0.9f, 1.0f}), Error);
  EXPECT_THROW(edit_set_style(before, {1}, {InkStyle::Kasure, 0.2f, 5.0f}), Error);
  EXPECT_THROW(edit_insert(before, line({0, 0}, {1, 1}, 1)), Error);
  EXPECT_THROW(edit_delete(before, {42}), Error);
  // An edit only applies to the state it was made from.
  StrokeSet other = before;
  apply(other, edit_delete(before, {1}));
  EXPECT_THROW(apply(other, edit_delete(before, {1})), Error);
}

TEST(StrokeEdits, SplitKeepsPicksStylesAndDrawnStrokes) {
  StrokeSet before = sample_set();
  // The artist unpicked stroke 1, styled stroke 3 and picked it, and drew one stroke.
  apply(before, edit_set_picked(before, {1}, false));
  const StrokeStyle light{InkStyle::NoutanLight, 3.0f / 12.0f, 2.0f};
  apply(before, edit_set_style(before, {3}, light));
  apply(before, edit_set_picked(before, {3}, true));
  apply(before, edit_insert(before, line({0, 300}, {90, 300})));
  // A re-vectorization at a smaller μ: stroke 1 in two halves, the others as they were, plus a
  // new outside piece elsewhere.
  const std::vector<Polyline2D> split{line({10, 10}, {55, 10}), line({55, 10}, {100, 10}),
                                      line({105, 12}, {200, 80}), line({50, 150}, {150, 150}),
                                      line({300, 300}, {400, 300})};
  const std::vector<Region> regions{Region::Outside, Region::Outside, Region::Outside,
                                    Region::Inside, Region::Outside};
  const StrokeEdit e = edit_split(before, split, regions);
  round_trip(before, e, [&](const StrokeSet& s) {
    ASSERT_EQ(s.strokes.size(), 6u);
    EXPECT_EQ(s.strokes[0].origin, StrokeOrigin::Drawn);  // kept, first
    EXPECT_FALSE(s.strokes[1].picked);                    // halves of the unpicked stroke 1
    EXPECT_FALSE(s.strokes[2].picked);
    EXPECT_TRUE(s.strokes[3].picked);      // stroke 2, picked by default
    EXPECT_TRUE(s.strokes[4].picked);      // stroke 3: the artist's pick …
    EXPECT_EQ(s.strokes[4].style, light);  // … and style
    EXPECT_TRUE(s.strokes[5].picked);      // new outside piece: default pick
    EXPECT_EQ(s.strokes[5].style, StrokeStyle{});
  });
}

TEST(Polyline2D, SnapsToTheNearestPointWithinTheTolerance) {
  const std::vector<Polyline2D> lines{{{{0, 0}, {10, 0}}, false}, {{{10, 3}, {20, 3}}, false}};
  EXPECT_EQ(snap_to_points(lines, {9.0f, 1.0f}, 3.0f), Eigen::Vector2f(10, 0));
  EXPECT_EQ(snap_to_points(lines, {10.0f, 2.2f}, 3.0f), Eigen::Vector2f(10, 3));
  EXPECT_EQ(snap_to_points(lines, {5.0f, 5.0f}, 3.0f), Eigen::Vector2f(5, 5));  // none close
}
