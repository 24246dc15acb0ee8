// Editing operations on a StrokeSet (paper §V.B: Split, Pick, Delete, Merge, Insert, Extend, and
// per-stroke thickness and style), each a pure function that returns the edit as data instead of
// changing the set. apply() and revert() are exact inverses, so the GUI wraps each edit in one
// QUndoCommand and the CLI, tests and autosave replay them the same way.
//
//   StrokeEdit.removed   (position in the set before the edit, stroke), positions ascending
//   StrokeEdit.inserted  (position in the set after the edit, stroke), positions ascending
// A changed stroke is removed and inserted at the same position with the same id.
// Bad arguments (unknown ids, too few points, thickness or style out of range) throw Error.
//
// Inputs   the StrokeSet as it is, stroke ids, points in image px (tolerances in px), and the
//          Thickness (simulation px) or StrokeStyle to set
// Outputs  a StrokeEdit (empty when nothing changes; the set is untouched); hit_test: the nearest
//          id within tolerance or nullopt; apply / revert change the set in place
// Errors   Error: unknown id, too few or non-finite points, bad Merge / Extend / Split arguments,
//          thickness or style out of range; apply / revert: a set changed since the edit
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/strokes/strokes.hpp"

namespace suiboku {

// What an edit does; it decides which steps of a drag merge, and names the edit in the undo
// history (translated by the GUI) and in errors.
enum class EditKind : std::uint8_t {
  Split,
  Pick,
  Unpick,
  Delete,
  Merge,
  Insert,
  Extend,
  Thickness,
  Style,
  Width
};
constexpr std::array<std::string_view, 10> enum_names(EditKind) {
  return {"Split",  "Pick",   "Unpick",    "Delete", "Merge",
          "Insert", "Extend", "Thickness", "Style",  "Width"};
}

struct StrokeEdit {
  EditKind kind = EditKind::Split;
  std::vector<std::pair<std::size_t, Stroke>> removed;
  std::vector<std::pair<std::size_t, Stroke>> inserted;
  std::uint64_t next_id_before = 0, next_id_after = 0;
  bool empty() const { return removed.empty() && inserted.empty(); }
};

// Throws Error when the set is not in the state the edit was made from.
void apply(StrokeSet& set, const StrokeEdit& edit);
void revert(StrokeSet& set, const StrokeEdit& edit);

// Split: the vectorized strokes give way to `polylines` (a re-vectorization at a new μ, one
// region each); a new stroke takes the pick, thickness and style of the old vectorized stroke it
// overlaps most (at least half its points within overlap_px), else the defaults and the default
// pick for its region. Drawn strokes stay.
struct SplitDefaults {
  DefaultPick pick = DefaultPick::Outside;
  Thickness thickness;
  StrokeStyle style;
  float overlap_px = 3.0f;
};
StrokeEdit edit_split(const StrokeSet& set, const std::vector<Polyline2D>& polylines,
                      const std::vector<Region>& regions, const SplitDefaults& defaults = {});

// The stroke nearest to `point` within `tolerance_px` (distance to its segments), if any.
std::optional<std::uint64_t> hit_test(const StrokeSet& set, const Eigen::Vector2f& point,
                                      float tolerance_px);

StrokeEdit edit_set_picked(const StrokeSet& set, const std::vector<std::uint64_t>& ids,
                           bool picked);
// Pick (or unpick) the stroke under `point`; an empty edit when nothing is within tolerance.
StrokeEdit edit_pick_at(const StrokeSet& set, const Eigen::Vector2f& point, float tolerance_px,
                        bool picked = true);
StrokeEdit edit_delete(const StrokeSet& set, const std::vector<std::uint64_t>& ids);
// Merge two open strokes at their nearest end points (reversing one as needed), bridging the gap
// with points at most a pixel apart: straight, or along `path` (from a's joining end to b's, as
// merge_ends() gives them: core/strokes/ink_bridge.hpp finds one along the drawing's ink). The
// result has a new id and sits where the first one was; it is picked if either was, outside if
// both were, keeps the first one's thickness and style, and is drawn (kept by Split) if either
// was drawn.
StrokeEdit edit_merge(const StrokeSet& set, std::uint64_t a, std::uint64_t b,
                      const std::vector<Eigen::Vector2f>& path = {});
// The two ends Merge joins: the nearest pair of ends, a's first. Throws Error like edit_merge.
std::pair<Eigen::Vector2f, Eigen::Vector2f> merge_ends(const StrokeSet& set, std::uint64_t a,
                                                       std::uint64_t b);
// Insert a new, picked, inside, drawn stroke (at least two finite points).
StrokeEdit edit_insert(const StrokeSet& set, const Polyline2D& shape,
                       const Thickness& thickness = {}, const StrokeStyle& style = {});
// Extend an open stroke with `points` at its end (or its start).
StrokeEdit edit_extend(const StrokeSet& set, std::uint64_t id,
                       const std::vector<Eigen::Vector2f>& points, bool at_end = true);
StrokeEdit edit_set_thickness(const StrokeSet& set, const std::vector<std::uint64_t>& ids,
                              const Thickness& thickness);
StrokeEdit edit_set_style(const StrokeSet& set, const std::vector<std::uint64_t>& ids,
                          const StrokeStyle& style);

// Composition, for one undo step per drag: whether `second` applied after `first` equals one
// edit that removes what `first` removed and inserts what `second` inserted (exact when each
// step's removals are the previous step's insertions), and that edit.
bool edits_chain(const StrokeEdit& first, const StrokeEdit& second);
StrokeEdit chain_edits(const StrokeEdit& first, const StrokeEdit& second);

// Range checks shared with the project file: throw Error naming `what`.
void check_thickness(const Thickness& t, const std::string& what);
void check_style(const StrokeStyle& s, const std::string& what);

}  // namespace suiboku
