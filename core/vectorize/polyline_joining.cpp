#include "core/vectorize/polyline_joining.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace suiboku {
namespace {

using Vec2 = Eigen::Vector2f;

// End e of line e / 2: the front (even e) or the back (odd e), with its outward tangent.
struct End {
  Vec2 p, t;
};

End end_of(const Polyline2D& line, bool back, float tangent_px) {
  const int n = static_cast<int>(line.points.size());
  const auto at = [&](int k) {
    return line.points[static_cast<std::size_t>(back ? n - 1 - k : k)];
  };
  const Vec2 p = at(0);
  Vec2 q = at(n - 1);
  for (int k = 1; k < n; ++k)
    if ((at(k) - p).norm() >= tangent_px) {
      q = at(k);
      break;
    }
  const Vec2 d = p - q;
  return {p, d.norm() > 0.0f ? Vec2(d.normalized()) : Vec2(0.0f, 0.0f)};
}

float angle_deg(const Vec2& a, const Vec2& b) {
  return std::acos(std::clamp(a.dot(b), -1.0f, 1.0f)) * 180.0f / std::numbers::pi_v<float>;
}

struct Joint {
  float cost;
  int a, b;  // end ids
};

// Candidate joints between ends of open lines, best first.
std::vector<Joint> candidate_joints(const std::vector<Polyline2D>& lines,
                                    const std::vector<End>& ends, const JoinOptions& o) {
  std::vector<Joint> joints;
  std::vector<float> lengths;
  for (const Polyline2D& l : lines) lengths.push_back(polyline_length(l));
  for (int a = 0; a < static_cast<int>(ends.size()); ++a) {
    const auto la = static_cast<std::size_t>(a / 2);
    if (lines[la].closed || lines[la].points.size() < 2) continue;
    for (int b = a + 1; b < static_cast<int>(ends.size()); ++b) {
      const auto lb = static_cast<std::size_t>(b / 2);
      if (lines[lb].closed || lines[lb].points.size() < 2) continue;
      const Vec2 gap = ends[static_cast<std::size_t>(b)].p - ends[static_cast<std::size_t>(a)].p;
      const float g = gap.norm();
      if (g > o.max_gap_px) continue;
      // A line closing on itself must be long enough to be a loop rather than a hook.
      if (la == lb && lengths[la] < 4.0f * o.max_gap_px) continue;
      const Vec2 ta = ends[static_cast<std::size_t>(a)].t, tb = ends[static_cast<std::size_t>(b)].t;
      float turn = angle_deg(ta, -tb);
      if (g > 2.0f) turn = std::max({turn, angle_deg(ta, gap / g), angle_deg(gap / g, -tb)});
      const bool fragment = std::min(lengths[la], lengths[lb]) < o.fragment_px;
      if (turn <= (fragment ? o.fragment_max_turn_deg : o.max_turn_deg))
        joints.push_back({turn + 2.0f * g, a, b});
    }
  }
  std::sort(joints.begin(), joints.end(),
            [](const Joint& x, const Joint& y) { return x.cost < y.cost; });
  return joints;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i)
    i = parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

// Appends line `l` entered at end `entry` (its front when even), bridging from the last point.
void append_line(const Polyline2D& l, bool reversed, Polyline2D& out) {
  std::vector<Vec2> pts = l.points;
  if (reversed) std::reverse(pts.begin(), pts.end());
  if (!out.points.empty()) {
    const Vec2 from = out.points.back(), to = pts.front();
    const int steps = static_cast<int>(std::ceil((to - from).norm()));
    for (int k = 1; k < steps; ++k)
      out.points.push_back(from +
                           (static_cast<float>(k) / static_cast<float>(steps)) * (to - from));
    if ((to - from).norm() < 0.5f) pts.erase(pts.begin());
  }
  out.points.insert(out.points.end(), pts.begin(), pts.end());
}

// Both ends of every line, front then back; closed and one-point lines get placeholders that
// candidate_joints skips.
std::vector<End> line_ends(const std::vector<Polyline2D>& lines, float tangent_px) {
  std::vector<End> ends;
  ends.reserve(2 * lines.size());
  for (const Polyline2D& l : lines) {
    const bool usable = !l.closed && l.points.size() >= 2;
    ends.push_back(usable ? end_of(l, false, tangent_px) : End{});
    ends.push_back(usable ? end_of(l, true, tangent_px) : End{});
  }
  return ends;
}

// The chosen joints: each end's partner end (-1 when free), and the lines' union-find forest
// with, per root, whether its chain closed on itself.
struct Joining {
  std::vector<int> partner, parent;
  std::vector<char> loop;
};

// Takes the candidate joints greedily, best first, each end joined at most once.
Joining join_ends(const std::vector<Polyline2D>& lines, const std::vector<End>& ends,
                  const JoinOptions& options) {
  Joining r;
  std::vector<int>& partner = r.partner;
  std::vector<int>& parent = r.parent;
  partner.assign(ends.size(), -1);
  parent.resize(lines.size());
  std::iota(parent.begin(), parent.end(), 0);
  r.loop.assign(lines.size(), 0);
  for (const Joint& j : candidate_joints(lines, ends, options)) {
    if (partner[static_cast<std::size_t>(j.a)] >= 0 || partner[static_cast<std::size_t>(j.b)] >= 0)
      continue;
    const int ra = find_root(parent, j.a / 2), rb = find_root(parent, j.b / 2);
    partner[static_cast<std::size_t>(j.a)] = j.b;
    partner[static_cast<std::size_t>(j.b)] = j.a;
    if (ra == rb) r.loop[static_cast<std::size_t>(ra)] = 1;
    parent[static_cast<std::size_t>(rb)] = ra;
    if (r.loop[static_cast<std::size_t>(rb)]) r.loop[static_cast<std::size_t>(ra)] = 1;
  }
  return r;
}

}  // namespace

std::vector<Polyline2D> join_polylines(const std::vector<Polyline2D>& lines,
                                       const JoinOptions& options,
                                       std::vector<std::vector<int>>* sources) {
  const int n = static_cast<int>(lines.size());
  Joining joining = join_ends(lines, line_ends(lines, options.tangent_px), options);
  std::vector<int>& partner = joining.partner;
  std::vector<int>& parent = joining.parent;
  const std::vector<char>& loop = joining.loop;

  std::vector<Polyline2D> out;
  std::vector<char> used(lines.size(), 0);
  const auto walk = [&](int entry) {  // from end `entry` along partners until a free end
    Polyline2D chain;
    std::vector<int> ids;
    for (int e = entry; e >= 0 && !used[static_cast<std::size_t>(e / 2)];) {
      const int l = e / 2;
      used[static_cast<std::size_t>(l)] = 1;
      ids.push_back(l);
      append_line(lines[static_cast<std::size_t>(l)], e % 2 == 1, chain);
      e = partner[static_cast<std::size_t>(e ^ 1)];
    }
    chain.closed = loop[static_cast<std::size_t>(find_root(parent, entry / 2))] != 0;
    if (chain.closed && chain.points.size() > 1 &&
        (chain.points.front() - chain.points.back()).norm() < 0.5f)
      chain.points.pop_back();
    out.push_back(std::move(chain));
    if (sources) sources->push_back(std::move(ids));
  };
  for (int i = 0; i < n; ++i) {  // chains with free ends first, from one of them
    if (used[static_cast<std::size_t>(i)] || lines[static_cast<std::size_t>(i)].closed) continue;
    if (partner[static_cast<std::size_t>(2 * i)] < 0)
      walk(2 * i);
    else if (partner[static_cast<std::size_t>(2 * i + 1)] < 0)
      walk(2 * i + 1);
  }
  for (int i = 0; i < n; ++i) {  // the rest: loops and closed input lines
    if (used[static_cast<std::size_t>(i)]) continue;
    if (lines[static_cast<std::size_t>(i)].closed) {
      used[static_cast<std::size_t>(i)] = 1;
      out.push_back(lines[static_cast<std::size_t>(i)]);
      if (sources) sources->push_back({i});
    } else {
      walk(2 * i);
    }
  }
  return out;
}

}  // namespace suiboku
