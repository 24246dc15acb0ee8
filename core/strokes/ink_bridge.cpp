#include "core/strokes/ink_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

struct Grid {
  int width = 0, height = 0;
  cv::Mat allowed, on_ink;  // CV_8UC1 each, 0 / 1
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool open(int x, int y) const { return inside(x, y) && allowed.at<std::uint8_t>(y, x) != 0; }
};

Grid make_grid(const cv::Mat& ink, const InkBridgeOptions& o) {
  if (ink.empty() || ink.type() != CV_8UC1)
    throw Error("Merge: the ink image must be a non-empty 8-bit grey image");
  Grid g;
  g.width = ink.cols;
  g.height = ink.rows;
  g.on_ink = ink < o.ink_below;  // 255 where ink
  cv::Mat paper = ink >= o.ink_below, distance;
  cv::distanceTransform(paper, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  g.allowed = distance <= o.reach_px;
  return g;
}

struct Node {
  float f;
  int index;
  bool operator>(const Node& other) const { return f > other.f; }
};

// A* from `start` to `goal` (pixel indices) over the open pixels; the pixels of the path.
std::optional<std::vector<int>> shortest_path(const Grid& g, int start, int goal,
                                              const InkBridgeOptions& o) {
  const int n = g.width * g.height;
  std::vector<float> cost(static_cast<std::size_t>(n), std::numeric_limits<float>::infinity());
  std::vector<int> from(static_cast<std::size_t>(n), -1);
  const auto heuristic = [&](int i) {
    return std::hypot(static_cast<float>(i % g.width - goal % g.width),
                      static_cast<float>(i / g.width - goal / g.width));
  };
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  cost[static_cast<std::size_t>(start)] = 0.0f;
  open.push({heuristic(start), start});
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const Node top = open.top();
    open.pop();
    const float here = cost[static_cast<std::size_t>(top.index)];
    if (top.f > here + heuristic(top.index) + 1e-3f) continue;  // a stale entry
    if (top.index == goal) break;
    const int x = top.index % g.width, y = top.index / g.width;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!g.open(nx, ny)) continue;
      const float step = k < 4 ? 1.0f : std::sqrt(2.0f);
      const float weight = g.on_ink.at<std::uint8_t>(ny, nx) ? 1.0f : o.off_ink_cost;
      const int next = ny * g.width + nx;
      const float c = here + step * weight;
      if (c >= cost[static_cast<std::size_t>(next)]) continue;
      cost[static_cast<std::size_t>(next)] = c;
      from[static_cast<std::size_t>(next)] = top.index;
      open.push({c + heuristic(next), next});
    }
  }
  if (goal != start && from[static_cast<std::size_t>(goal)] < 0) return std::nullopt;
  std::vector<int> path{goal};
  while (path.back() != start) path.push_back(from[static_cast<std::size_t>(path.back())]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::optional<std::vector<Eigen::Vector2f>> ink_bridge(const cv::Mat& ink,
                                                       const Eigen::Vector2f& from,
                                                       const Eigen::Vector2f& to,
                                                       const InkBridgeOptions& options) {
  const Grid g = make_grid(ink, options);
  if (!from.allFinite() || !to.allFinite()) return std::nullopt;
  // A gap no wider than the reach needs no support: its straight bridge stays that close to ink.
  if ((to - from).norm() <= options.reach_px) return std::vector<Eigen::Vector2f>{from, to};
  const int fx = static_cast<int>(std::lround(from.x())),
            fy = static_cast<int>(std::lround(from.y()));
  const int tx = static_cast<int>(std::lround(to.x())), ty = static_cast<int>(std::lround(to.y()));
  if (!g.open(fx, fy) || !g.open(tx, ty)) return std::nullopt;
  const auto pixels = shortest_path(g, fy * g.width + fx, ty * g.width + tx, options);
  if (!pixels) return std::nullopt;
  std::vector<Eigen::Vector2f> path{from};
  for (std::size_t k = 1; k + 1 < pixels->size(); ++k)
    path.emplace_back(static_cast<float>((*pixels)[k] % g.width),
                      static_cast<float>((*pixels)[k] / g.width));
  path.push_back(to);
  float length = 0.0f;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  if (options.max_length_px > 0.0f && length > options.max_length_px) return std::nullopt;
  return path;
}

}  // namespace suiboku
