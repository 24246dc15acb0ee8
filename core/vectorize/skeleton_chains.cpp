#include "core/vectorize/skeleton_chains.hpp"

#include <array>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

// A padded copy of the skeleton (one zero pixel all round) so neighbours need no bounds checks.
class Grid {
 public:
  explicit Grid(const cv::Mat& skeleton)
      : cols_(skeleton.cols + 2), cells_(static_cast<std::size_t>((skeleton.rows + 2) * cols_), 0) {
    // Ring offsets clockwise from north: N NE E SE S SW W NW (even indices are 4-neighbours).
    ring_ = {-cols_, -cols_ + 1, 1, cols_ + 1, cols_, cols_ - 1, -1, -cols_ - 1};
    for (int y = 0; y < skeleton.rows; ++y) {
      const uchar* row = skeleton.ptr<uchar>(y);
      for (int x = 0; x < skeleton.cols; ++x)
        if (row[x]) {
          cells_[static_cast<std::size_t>(index(x, y))] = 1;
          pixels_.push_back(index(x, y));
        }
    }
  }
  int index(int x, int y) const { return (y + 1) * cols_ + (x + 1); }
  Eigen::Vector2i position(int i) const { return {i % cols_ - 1, i / cols_ - 1}; }
  bool on(int i) const { return cells_[static_cast<std::size_t>(i)] != 0; }
  void clear(int i) { cells_[static_cast<std::size_t>(i)] = 0; }
  const std::array<int, 8>& ring() const { return ring_; }
  const std::vector<int>& pixels() const { return pixels_; }
  void drop_cleared() {
    std::erase_if(pixels_, [&](int i) { return !on(i); });
  }

  int degree(int i) const {
    int d = 0;
    for (const int o : ring_) d += on(i + o);
    return d;
  }

  // Number of 8-connected groups among the neighbours of i, within its ring: ring neighbours
  // touch, and so do two 4-neighbours with a corner between them (N and E, …).
  int neighbour_groups(int i) const {
    std::array<bool, 8> p{};
    for (int k = 0; k < 8; ++k)
      p[static_cast<std::size_t>(k)] = on(i + ring_[static_cast<std::size_t>(k)]);
    std::array<int, 8> parent{0, 1, 2, 3, 4, 5, 6, 7};
    const auto find = [&](int a) {
      while (parent[static_cast<std::size_t>(a)] != a) a = parent[static_cast<std::size_t>(a)];
      return a;
    };
    const auto join = [&](int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); };
    for (int k = 0; k < 8; ++k) {
      const int k1 = (k + 1) % 8, k2 = (k + 2) % 8;
      if (p[static_cast<std::size_t>(k)] && p[static_cast<std::size_t>(k1)]) join(k, k1);
      if (k % 2 == 0 && p[static_cast<std::size_t>(k)] && p[static_cast<std::size_t>(k2)])
        join(k, k2);
    }
    int groups = 0;
    for (int k = 0; k < 8; ++k) groups += p[static_cast<std::size_t>(k)] && find(k) == k;
    return groups;
  }

 private:
  int cols_;
  std::vector<uchar> cells_;
  std::array<int, 8> ring_{};
  std::vector<int> pixels_;
};

// Drops pixels that have two or more neighbours, all in one group: the skeleton stays connected
// without them and no end point is lost.
void drop_redundant_pixels(Grid& grid) {
  for (const int i : grid.pixels())
    if (grid.degree(i) >= 2 && grid.neighbour_groups(i) == 1) grid.clear(i);
  grid.drop_cleared();
}

// The next pixel after `at` when arriving from `from`: its one other neighbour (at has degree 2).
int next_pixel(const Grid& grid, int from, int at) {
  for (const int o : grid.ring())
    if (grid.on(at + o) && at + o != from) return at + o;
  return -1;
}

void prune_spurs(Grid& grid, int max_length) {
  std::vector<int> walk;
  for (const int end : grid.pixels()) {
    if (!grid.on(end) || grid.degree(end) != 1) continue;
    walk.assign(1, end);
    int from = -1, at = end;
    bool reached_junction = false;
    while (static_cast<int>(walk.size()) <= max_length) {
      const int next = next_pixel(grid, from, at);
      if (next < 0) break;
      if (grid.degree(next) >= 3) {
        reached_junction = true;
        break;
      }
      if (grid.degree(next) != 2) break;  // another free end: an isolated short piece, kept
      walk.push_back(next);
      from = at;
      at = next;
    }
    if (reached_junction)
      for (const int i : walk) grid.clear(i);
  }
  grid.drop_cleared();
}

}  // namespace

std::vector<PixelChain> trace_skeleton(const cv::Mat& skeleton, const SkeletonOptions& options) {
  if (skeleton.type() != CV_8UC1) throw Error("skeleton tracing needs a CV_8UC1 image");
  Grid grid(skeleton);
  drop_redundant_pixels(grid);
  if (options.spur_length_px > 0) {
    prune_spurs(grid, options.spur_length_px);
    drop_redundant_pixels(grid);
  }

  std::vector<char> visited(static_cast<std::size_t>(grid.index(skeleton.cols, skeleton.rows)) + 1,
                            0);
  std::vector<PixelChain> chains;
  const auto is_node = [&](int i) { return grid.degree(i) != 2; };

  // Open chains: from every node (end point or junction) along each of its arms.
  for (const int node : grid.pixels()) {
    if (!is_node(node)) continue;
    for (const int o : grid.ring()) {
      const int first = node + o;
      if (!grid.on(first)) continue;
      if (is_node(first)) {
        // Two nodes side by side: a junction cluster's inside (skipped) or a two-pixel piece.
        if (first > node && grid.degree(node) < 3 && grid.degree(first) < 3)
          chains.push_back({{grid.position(node), grid.position(first)}, false});
        continue;
      }
      if (visited[static_cast<std::size_t>(first)]) continue;
      PixelChain chain;
      chain.pixels.push_back(grid.position(node));
      int from = node, at = first;
      while (true) {
        visited[static_cast<std::size_t>(at)] = 1;
        chain.pixels.push_back(grid.position(at));
        if (is_node(at)) break;
        const int next = next_pixel(grid, from, at);
        from = at;
        at = next;
      }
      chains.push_back(std::move(chain));
    }
  }
  // What is left are closed loops of degree-2 pixels.
  for (const int start : grid.pixels()) {
    if (visited[static_cast<std::size_t>(start)] || is_node(start)) continue;
    PixelChain loop;
    loop.closed = true;
    int from = -1, at = start;
    while (!visited[static_cast<std::size_t>(at)]) {
      visited[static_cast<std::size_t>(at)] = 1;
      loop.pixels.push_back(grid.position(at));
      const int next = next_pixel(grid, from, at);
      from = at;
      at = next;
    }
    chains.push_back(std::move(loop));
  }
  return chains;
}

}  // namespace suiboku
