#include "core/lines/line_chaining.hpp"

namespace suiboku {
namespace {

// partner[end] is the end (2·segment + side) that shares its key, or -1 at a free end or a
// junction. workspace[key] holds the first end seen at that key; a second end pairs with it; a
// third marks the key as a junction (-2) and unpairs everything there. The workspace is left all
// -1 again, so callers can reuse it across calls without clearing it.
std::vector<int> pair_segment_ends(const std::vector<LineSegment>& segments, int key_count,
                                   std::vector<int>& workspace) {
  const int ns = static_cast<int>(segments.size());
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
  return partner;
}

// Where the chain through s0 starts: its segment and the side it is entered by.
struct ChainStart {
  int segment = 0;
  int entry = 0;
  bool closed = false;  // the chain is a loop; it starts at s0
};

// Walks backwards to the first segment of the chain, or around a loop back to s0.
ChainStart find_chain_start(const std::vector<int>& partner, int s0, int ns) {
  int s = s0, entry = 0;
  for (int steps = 0; steps <= ns; ++steps) {
    const int e = partner[static_cast<std::size_t>(2 * s + entry)];
    if (e < 0) break;
    if ((e >> 1) == s0) return {s0, 0, true};
    s = e >> 1;
    entry = 1 - (e & 1);
  }
  return {s, entry, false};
}

// Follows the chain forwards from its start, marking its segments used.
Polyline trace_chain(const std::vector<LineSegment>& segments, const std::vector<int>& partner,
                     ChainStart start, LineType type, std::vector<char>& used) {
  int s = start.segment, entry = start.entry;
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
  if (start.closed && line.points.size() > 3) {
    line.points.pop_back();  // equals the first point
    line.strength.pop_back();
    line.closed = true;
  }
  return line;
}

}  // namespace

void chain_segments(const std::vector<LineSegment>& segments, LineType type, int key_count,
                    std::vector<int>& workspace, std::vector<Polyline>& out) {
  const int ns = static_cast<int>(segments.size());
  if (ns == 0) return;
  const std::vector<int> partner = pair_segment_ends(segments, key_count, workspace);
  std::vector<char> used(static_cast<std::size_t>(ns), 0);
  for (int s0 = 0; s0 < ns; ++s0) {
    if (used[static_cast<std::size_t>(s0)]) continue;
    const ChainStart start = find_chain_start(partner, s0, ns);
    out.push_back(trace_chain(segments, partner, start, type, used));
  }
}

}  // namespace suiboku
