#include "core/strokes/stroke_edits.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/strokes/stroke_picking.hpp"

namespace suiboku {
namespace {

const Stroke& stroke_or_throw(const StrokeSet& set, std::uint64_t id) {
  const Stroke* s = set.find(id);
  if (!s) throw Error("no stroke with id " + std::to_string(id));
  return *s;
}

// The positions of the strokes with these ids, ascending, each once; throws on an unknown id.
std::vector<std::size_t> positions_of(const StrokeSet& set, const std::vector<std::uint64_t>& ids) {
  std::vector<std::size_t> positions;
  for (const std::uint64_t id : ids) {
    stroke_or_throw(set, id);
    positions.push_back(*set.index_of(id));
  }
  std::sort(positions.begin(), positions.end());
  positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
  return positions;
}

// An edit that replaces the given strokes in place by changed copies.
template <typename Change>
StrokeEdit modify(const StrokeSet& set, const std::vector<std::uint64_t>& ids, EditKind kind,
                  Change change) {
  StrokeEdit e;
  e.kind = kind;
  e.next_id_before = e.next_id_after = set.next_id;
  const std::vector<std::size_t> positions = positions_of(set, ids);
  for (const std::size_t p : positions) {
    Stroke after = set.strokes[p];
    change(after);
    if (after == set.strokes[p]) continue;  // nothing to undo
    e.removed.emplace_back(p, set.strokes[p]);
    e.inserted.emplace_back(p, std::move(after));
  }
  return e;
}

void check_points(const std::vector<Eigen::Vector2f>& points, std::size_t min_count,
                  const std::string& what) {
  if (points.size() < min_count)
    throw Error(what + ": needs at least " + std::to_string(min_count) + " points");
  for (const auto& p : points)
    if (!p.allFinite()) throw Error(what + ": a point is not finite");
}

// Points from a to b at most a pixel apart, a and b excluded.
void bridge(std::vector<Eigen::Vector2f>& out, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const int steps = static_cast<int>(std::ceil((b - a).norm()));
  for (int k = 1; k < steps; ++k) out.push_back(a + (b - a) * (static_cast<float>(k) / steps));
}

// Which old vectorized stroke each point is near: a grid of cells overlap_px wide.
class StrokeGrid {
 public:
  StrokeGrid(const StrokeSet& set, float cell) : cell_(cell) {
    for (std::size_t i = 0; i < set.strokes.size(); ++i) {
      const Stroke& s = set.strokes[i];
      if (s.origin != StrokeOrigin::Vectorized) continue;
      for (const auto& p : s.shape.points) cells_[key(p)].push_back({i, p});
    }
  }
  // Index of the stroke with most points of `line` near it, and how many.
  std::pair<std::size_t, std::size_t> best(const Polyline2D& line) const {
    std::unordered_map<std::size_t, std::size_t> votes;
    std::vector<std::size_t> near;
    for (const auto& p : line.points) {
      near.clear();
      const auto [cx, cy] = cell_of(p);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(pack(cx + dx, cy + dy));
          if (it == cells_.end()) continue;
          for (const auto& [index, q] : it->second)
            if ((q - p).norm() <= cell_ && std::find(near.begin(), near.end(), index) == near.end())
              near.push_back(index);
        }
      for (const std::size_t i : near) ++votes[i];
    }
    std::pair<std::size_t, std::size_t> top{0, 0};
    for (const auto& [index, count] : votes)
      if (count > top.second || (count == top.second && index < top.first)) top = {index, count};
    return top;
  }

 private:
  std::pair<long, long> cell_of(const Eigen::Vector2f& p) const {
    return {static_cast<long>(std::floor(p.x() / cell_)),
            static_cast<long>(std::floor(p.y() / cell_))};
  }
  static long long pack(long x, long y) {
    return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL);
  }
  long long key(const Eigen::Vector2f& p) const {
    const auto [x, y] = cell_of(p);
    return pack(x, y);
  }
  float cell_;
  std::unordered_map<long long, std::vector<std::pair<std::size_t, Eigen::Vector2f>>> cells_;
};

}  // namespace

void check_thickness(const Thickness& t, const std::string& what) {
  if (!(std::isfinite(t.t_min) && std::isfinite(t.t_max) && t.t_min > 0.0f && t.t_min <= t.t_max))
    throw Error(what + ": thickness needs 0 < t_min <= t_max (got " + std::to_string(t.t_min) +
                ", " + std::to_string(t.t_max) + ")");
}

void check_style(const StrokeStyle& s, const std::string& what) {
  if (!(s.dipped_ratio >= kMinDippedRatio - 1e-6f && s.dipped_ratio <= kMaxDippedRatio + 1e-6f))
    throw Error(what + ": dipped ratio must lie in [1/12, 7/12] (got " +
                std::to_string(s.dipped_ratio) + ")");
  if (!(s.dip_time_s >= kMinDipTime && s.dip_time_s <= kMaxDipTime))
    throw Error(what + ": dipping time must lie in [0.5, 3] s (got " +
                std::to_string(s.dip_time_s) + ")");
}

namespace {

// Takes `out` (positions in the set as it is) out and puts `in` (positions in the result) in:
// apply and revert are this with the lists swapped.
void exchange(StrokeSet& set, const std::vector<std::pair<std::size_t, Stroke>>& out,
              const std::vector<std::pair<std::size_t, Stroke>>& in, std::uint64_t id_from,
              std::uint64_t id_to, EditKind kind) {
  const Error changed(std::string(enum_name(kind)).append(": the strokes have changed since"));
  if (set.next_id != id_from) throw changed;
  for (auto it = out.rbegin(); it != out.rend(); ++it) {
    if (it->first >= set.strokes.size() || set.strokes[it->first].id != it->second.id)
      throw changed;
    set.strokes.erase(set.strokes.begin() + static_cast<std::ptrdiff_t>(it->first));
  }
  for (const auto& [pos, stroke] : in) {
    if (pos > set.strokes.size()) throw changed;
    set.strokes.insert(set.strokes.begin() + static_cast<std::ptrdiff_t>(pos), stroke);
  }
  set.next_id = id_to;
}

}  // namespace

void apply(StrokeSet& set, const StrokeEdit& e) {
  exchange(set, e.removed, e.inserted, e.next_id_before, e.next_id_after, e.kind);
}

void revert(StrokeSet& set, const StrokeEdit& e) {
  exchange(set, e.inserted, e.removed, e.next_id_after, e.next_id_before, e.kind);
}

StrokeEdit edit_split(const StrokeSet& set, const std::vector<Polyline2D>& polylines,
                      const std::vector<Region>& regions, const SplitDefaults& d) {
  if (regions.size() != polylines.size()) throw Error("Split: one region per polyline is needed");
  check_thickness(d.thickness, "Split");
  check_style(d.style, "Split");
  StrokeEdit e;
  e.kind = EditKind::Split;
  e.next_id_before = set.next_id;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < set.strokes.size(); ++i) {
    if (set.strokes[i].origin == StrokeOrigin::Vectorized)
      e.removed.emplace_back(i, set.strokes[i]);
    else
      ++kept;
  }
  const StrokeGrid grid(set, d.overlap_px);
  std::uint64_t next = set.next_id;
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    Stroke s;
    s.id = next++;
    s.shape = polylines[i];
    s.region = regions[i];
    s.picked = d.pick == DefaultPick::All ||
               ((d.pick == DefaultPick::Outside || d.pick == DefaultPick::Auto) &&
                s.region == Region::Outside);
    s.thickness = d.thickness;
    s.style = d.style;
    const auto [index, count] = grid.best(s.shape);
    if (count > 0 && 2 * count >= s.shape.points.size()) {
      const Stroke& old = set.strokes[index];
      s.picked = old.picked;
      s.thickness = old.thickness;
      s.style = old.style;
    }
    e.inserted.emplace_back(kept + i, std::move(s));
  }
  e.next_id_after = next;
  return e;
}

std::optional<std::uint64_t> hit_test(const StrokeSet& set, const Eigen::Vector2f& point,
                                      float tolerance_px) {
  std::optional<std::uint64_t> hit;
  float best = tolerance_px;
  for (const Stroke& s : set.strokes) {
    const float d = distance_to_stroke(s.shape, point);
    if (d <= best) {
      best = d;
      hit = s.id;
    }
  }
  return hit;
}

StrokeEdit edit_set_picked(const StrokeSet& set, const std::vector<std::uint64_t>& ids,
                           bool picked) {
  return modify(set, ids, picked ? EditKind::Pick : EditKind::Unpick,
                [&](Stroke& s) { s.picked = picked; });
}

StrokeEdit edit_pick_at(const StrokeSet& set, const Eigen::Vector2f& point, float tolerance_px,
                        bool picked) {
  const auto hit = hit_test(set, point, tolerance_px);
  if (!hit) {
    StrokeEdit e;
    e.kind = picked ? EditKind::Pick : EditKind::Unpick;
    e.next_id_before = e.next_id_after = set.next_id;
    return e;
  }
  return edit_set_picked(set, {*hit}, picked);
}

StrokeEdit edit_delete(const StrokeSet& set, const std::vector<std::uint64_t>& ids) {
  StrokeEdit e;
  e.kind = EditKind::Delete;
  e.next_id_before = e.next_id_after = set.next_id;
  const std::vector<std::size_t> positions = positions_of(set, ids);
  for (const std::size_t p : positions) e.removed.emplace_back(p, set.strokes[p]);
  return e;
}

namespace {

// a's and b's points oriented so that a's tail meets b's head at their nearest ends.
std::pair<std::vector<Eigen::Vector2f>, std::vector<Eigen::Vector2f>> merge_oriented(
    const StrokeSet& set, std::uint64_t a_id, std::uint64_t b_id) {
  if (a_id == b_id) throw Error("Merge: a stroke cannot be merged with itself");
  const Stroke& a = stroke_or_throw(set, a_id);
  const Stroke& b = stroke_or_throw(set, b_id);
  if (a.shape.closed || b.shape.closed) throw Error("Merge: closed strokes have no ends to join");
  std::vector<Eigen::Vector2f> pa = a.shape.points, pb = b.shape.points;
  const float d[4] = {(pa.back() - pb.front()).norm(), (pa.back() - pb.back()).norm(),
                      (pa.front() - pb.front()).norm(), (pa.front() - pb.back()).norm()};
  const int best = static_cast<int>(std::min_element(d, d + 4) - d);
  if (best == 1 || best == 3) std::reverse(pb.begin(), pb.end());
  if (best == 2 || best == 3) std::reverse(pa.begin(), pa.end());
  return {std::move(pa), std::move(pb)};
}

}  // namespace

std::pair<Eigen::Vector2f, Eigen::Vector2f> merge_ends(const StrokeSet& set, std::uint64_t a,
                                                       std::uint64_t b) {
  const auto [pa, pb] = merge_oriented(set, a, b);
  return {pa.back(), pb.front()};
}

StrokeEdit edit_merge(const StrokeSet& set, std::uint64_t a_id, std::uint64_t b_id,
                      const std::vector<Eigen::Vector2f>& path) {
  auto [pa, pb] = merge_oriented(set, a_id, b_id);
  const Stroke& a = *set.find(a_id);
  const Stroke& b = *set.find(b_id);
  Stroke merged = a;
  merged.id = set.next_id;
  merged.shape.points = pa;
  // The bridge's corners: a's end, the path's inner points, b's start; straight between them.
  std::vector<Eigen::Vector2f> corners{pa.back()};
  if (path.size() > 2) corners.insert(corners.end(), path.begin() + 1, path.end() - 1);
  corners.push_back(pb.front());
  for (std::size_t k = 1; k < corners.size(); ++k) {
    bridge(merged.shape.points, corners[k - 1], corners[k]);
    if (k + 1 < corners.size()) merged.shape.points.push_back(corners[k]);
  }
  const bool joined = (pa.back() - pb.front()).norm() == 0.0f && corners.size() == 2;
  merged.shape.points.insert(merged.shape.points.end(), pb.begin() + (joined ? 1 : 0), pb.end());
  merged.picked = a.picked || b.picked;
  merged.region =
      a.region == Region::Outside && b.region == Region::Outside ? Region::Outside : Region::Inside;
  merged.origin = a.origin == StrokeOrigin::Drawn || b.origin == StrokeOrigin::Drawn
                      ? StrokeOrigin::Drawn
                      : StrokeOrigin::Vectorized;

  StrokeEdit e;
  e.kind = EditKind::Merge;
  e.next_id_before = set.next_id;
  e.next_id_after = set.next_id + 1;
  const std::size_t ia = *set.index_of(a_id), ib = *set.index_of(b_id);
  e.removed.emplace_back(std::min(ia, ib), set.strokes[std::min(ia, ib)]);
  e.removed.emplace_back(std::max(ia, ib), set.strokes[std::max(ia, ib)]);
  // After both are gone, a's slot is ia if it came first, else ia − 1.
  e.inserted.emplace_back(ia < ib ? ia : ia - 1, std::move(merged));
  return e;
}

StrokeEdit edit_insert(const StrokeSet& set, const Polyline2D& shape, const Thickness& thickness,
                       const StrokeStyle& style) {
  check_points(shape.points, 2, "Insert");
  check_thickness(thickness, "Insert");
  check_style(style, "Insert");
  Stroke s;
  s.id = set.next_id;
  s.shape = shape;
  s.picked = true;
  s.region = Region::Inside;
  s.origin = StrokeOrigin::Drawn;
  s.thickness = thickness;
  s.style = style;
  StrokeEdit e;
  e.kind = EditKind::Insert;
  e.next_id_before = set.next_id;
  e.next_id_after = set.next_id + 1;
  e.inserted.emplace_back(set.strokes.size(), std::move(s));
  return e;
}

StrokeEdit edit_extend(const StrokeSet& set, std::uint64_t id,
                       const std::vector<Eigen::Vector2f>& points, bool at_end) {
  check_points(points, 1, "Extend");
  if (stroke_or_throw(set, id).shape.closed) throw Error("Extend: a closed stroke has no end");
  return modify(set, {id}, EditKind::Extend, [&](Stroke& s) {
    auto& p = s.shape.points;
    if (at_end) {
      p.insert(p.end(), points.begin(), points.end());
    } else {
      p.insert(p.begin(), points.rbegin(), points.rend());
    }
  });
}

StrokeEdit edit_set_thickness(const StrokeSet& set, const std::vector<std::uint64_t>& ids,
                              const Thickness& thickness) {
  check_thickness(thickness, "Thickness");
  return modify(set, ids, EditKind::Thickness, [&](Stroke& s) { s.thickness = thickness; });
}

StrokeEdit edit_set_style(const StrokeSet& set, const std::vector<std::uint64_t>& ids,
                          const StrokeStyle& style) {
  check_style(style, "Style");
  return modify(set, ids, EditKind::Style, [&](Stroke& s) { s.style = style; });
}

bool edits_chain(const StrokeEdit& a, const StrokeEdit& b) {
  if (a.inserted.size() != b.removed.size() || a.next_id_after != b.next_id_before) return false;
  for (std::size_t i = 0; i < a.inserted.size(); ++i)
    if (a.inserted[i].first != b.removed[i].first || !(a.inserted[i].second == b.removed[i].second))
      return false;
  return true;
}

StrokeEdit chain_edits(const StrokeEdit& a, const StrokeEdit& b) {
  StrokeEdit e = a;
  e.inserted = b.inserted;
  e.next_id_after = b.next_id_after;
  return e;
}

}  // namespace suiboku
