#include "core/lines/line_chaining.hpp"

namespace suiboku {

void chain_segments(const std::vector<LineSegment>& segments, LineType type, int key_count,
                    std::vector<int>& workspace, std::vector<Polyline>& out) {
  const int ns = static_cast<int>(segments.size());
  if (ns == 0) return;
  // workspace[key] holds the first end seen at that key (end = 2·segment + side); a second end
  // pairs with it; a third marks the key as a junction (-2) and unpairs everything there.
  if (static_cast<int>(workspace.size()) < key_count)
    workspace.resize(static_cast<std::size_t>(key_count), -1);
  std::vector<int> partner(static_cast<std::size_t>(ns) * 2, -1);
  for (int e = 0; e < 2 * ns; ++e) {
    const int key = segments[static_cast<std::size_t>(e >> 1)].key[e & 1];
    if (key < 0) continue;
    int& slot = workspace[static_cast<std::size_t>(key)];
    if (slot == -1) {
      slot = e;
    } else if (slot >= 0 && partner[static_cast<std::size_t>(slot)] < 0) {
      partner[static_cast<std::size_t>(slot)] = e;
      partner[static_cast<std::size_t>(e)] = slot;
    } else if (slot >= 0) {  // third end: a junction
      partner[static_cast<std::size_t>(partner[static_cast<std::size_t>(slot)])] = -1;
      partner[static_cast<std::size_t>(slot)] = -1;
      slot = -2;
    }
  }
  for (const LineSegment& s : segments)
    for (int key : s.key)
      if (key >= 0) workspace[static_cast<std::size_t>(key)] = -1;

  std::vector<char> used(static_cast<std::size_t>(ns), 0);
  for (int s0 = 0; s0 < ns; ++s0) {
    if (used[static_cast<std::size_t>(s0)]) continue;
    // Walk backwards to the first segment of the chain, or around a loop back to s0.
    int s = s0, entry = 0;
    bool closed = false;
    for (int steps = 0; steps <= ns; ++steps) {
      const int e = partner[static_cast<std::size_t>(2 * s + entry)];
      if (e < 0) break;
      if ((e >> 1) == s0) {
        closed = true;
        s = s0;
        entry = 0;
        break;
      }
      s = e >> 1;
      entry = 1 - (e & 1);
    }
    Polyline line;
    line.type = type;
    const LineSegment& first = segments[static_cast<std::size_t>(s)];
    line.points.push_back(first.p[entry]);
    line.strength.push_back(first.strength[entry]);
    for (;;) {
      used[static_cast<std::size_t>(s)] = 1;
      const LineSegment& seg = segments[static_cast<std::size_t>(s)];
      line.points.push_back(seg.p[1 - entry]);
      line.strength.push_back(seg.strength[1 - entry]);
      const int e = partner[static_cast<std::size_t>(2 * s + 1 - entry)];
      if (e < 0 || used[static_cast<std::size_t>(e >> 1)]) break;
      s = e >> 1;
      entry = e & 1;
    }
    if (closed && line.points.size() > 3) {
      line.points.pop_back();  // equals the first point
      line.strength.pop_back();
      line.closed = true;
    }
    out.push_back(std::move(line));
  }
}

}  // namespace suiboku
