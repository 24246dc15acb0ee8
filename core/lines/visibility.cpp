#include "core/lines/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/parallel.hpp"

namespace suiboku {
namespace {

struct Sample {
  Eigen::Vector3f point;
  float strength;
  float arc_px;  // image arc length from the polyline's start
  bool vertex;   // an original point of the polyline (kept in the output)
  bool visible;
};

// Flips runs shorter than min_run to the state around them (both neighbours agree, or the run
// touches an end and the only neighbour decides).
void smooth_runs(std::vector<Sample>& s, float min_run) {
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t i = 0;
    while (i < s.size()) {
      std::size_t j = i;
      while (j < s.size() && s[j].visible == s[i].visible) ++j;
      const float len = s[j - 1].arc_px - s[i].arc_px;
      const bool has_before = i > 0, has_after = j < s.size();
      if (len < min_run && (has_before || has_after)) {
        const bool flip_to = has_before ? s[i - 1].visible : s[j].visible;
        if (!(has_before && has_after && s[i - 1].visible != s[j].visible))
          for (std::size_t k = i; k < j; ++k) s[k].visible = flip_to;
      }
      i = j;
    }
  }
}

}  // namespace

bool point_visible(const Eigen::Vector3f& world, const Camera& camera, const DepthBuffer& depth) {
  const Eigen::Vector3d c = camera.to_camera(world.cast<double>());
  if (camera.projection == Projection::Perspective && c.z() <= 0.0) return false;
  const Eigen::Vector2d p = camera.project_camera(c);
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) return false;
  const float z = static_cast<float>(c.z());
  const auto passes = [&](int px, int py) {
    const int i = depth.index(px, py);
    const int f = depth.face[static_cast<std::size_t>(i)];
    return f < 0 || z <= depth.depth_at(i) + depth.face_offset[static_cast<std::size_t>(f)];
  };
  if (passes(x, y)) return true;
  // Like a drawn line's fragments, a point counts as seen when a pixel next to it passes: a
  // contour sits exactly where the surface turns away, so its own pixel is often covered by the
  // surface just in front of it while the neighbour beyond the silhouette is empty.
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = x + dx, py = y + dy;
      if ((dx || dy) && px >= 0 && py >= 0 && px < depth.width && py < depth.height &&
          passes(px, py))
        return true;
    }
  return false;
}

namespace {

// Samples along the polyline's image every step_px (and its vertices), each depth-tested.
void sample_line(const Polyline& line, const Camera& camera, const DepthBuffer& depth,
                 const VisibilityOptions& options, std::vector<Sample>& samples) {
  const std::size_t n = line.points.size();
  const std::size_t nseg = line.closed ? n : n - 1;
  samples.clear();
  float arc = 0.0f;
  for (std::size_t i = 0; i < nseg; ++i) {
    const std::size_t j = (i + 1) % n;
    const float len = (line.image[j] - line.image[i]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / options.step_px)));
    for (int k = 0; k < steps; ++k) {
      const float t = static_cast<float>(k) / static_cast<float>(steps);
      const Eigen::Vector3f p = line.points[i] + t * (line.points[j] - line.points[i]);
      samples.push_back({p, line.strength[i] + t * (line.strength[j] - line.strength[i]),
                         arc + t * len, k == 0, point_visible(p, camera, depth)});
    }
    arc += len;
  }
  if (!line.closed) {
    samples.push_back({line.points[n - 1], line.strength[n - 1], arc, true,
                       point_visible(line.points[n - 1], camera, depth)});
  }
}

// One polyline's visible and hidden pieces, appended to `out`; `samples` is scratch.
void split_by_visibility(const Polyline& line, const Camera& camera, const DepthBuffer& depth,
                         const VisibilityOptions& options, std::vector<Sample>& samples,
                         std::vector<Polyline>& out) {
  if (line.points.size() < 2) return;
  sample_line(line, camera, depth, options, samples);
  smooth_runs(samples, options.min_run_px);

  const bool uniform = std::all_of(samples.begin(), samples.end(), [&](const Sample& s) {
    return s.visible == samples[0].visible;
  });
  if (uniform) {
    if (samples[0].visible || options.keep_hidden) {
      Polyline copy = line;
      copy.visible = samples[0].visible;
      out.push_back(std::move(copy));
    }
    return;
  }
  // For a loop, start at a change of state so that no piece wraps around the seam.
  std::size_t start = 0;
  if (line.closed)
    while (samples[start].visible == samples[(start + samples.size() - 1) % samples.size()].visible)
      ++start;
  const std::size_t total = samples.size() + (line.closed ? 1 : 0);
  Polyline piece;
  const auto flush = [&]() {
    if (piece.points.size() >= 2 && (piece.visible || options.keep_hidden)) {
      out.push_back(piece);
    }
    piece.points.clear();
    piece.strength.clear();
  };
  for (std::size_t k = 0; k < total; ++k) {
    const Sample& s = samples[(start + k) % samples.size()];
    if (k == 0 || s.visible != piece.visible) {
      if (k > 0) {
        // Close the piece at this sample so that pieces meet without a gap.
        piece.points.push_back(s.point);
        piece.strength.push_back(s.strength);
        flush();
      }
      piece.type = line.type;
      piece.visible = s.visible;
      piece.closed = false;
      piece.points.push_back(s.point);
      piece.strength.push_back(s.strength);
      continue;
    }
    if (s.vertex || k + 1 == total) {
      piece.points.push_back(s.point);
      piece.strength.push_back(s.strength);
    }
  }
  flush();
}

}  // namespace

// Polylines in chunks over the cores, joined in chunk order: the serial loop's output.
LineSet remove_hidden_lines(const LineSet& lines, const Camera& camera, const DepthBuffer& depth,
                            const VisibilityOptions& options) {
  constexpr int kGrain = 64;
  constexpr int kParallelFrom = 2000;  // polylines; the bunny's view has about 800
  const int n = static_cast<int>(lines.polylines.size());
  std::vector<std::vector<Polyline>> parts(static_cast<std::size_t>(chunk_count(n, kGrain)));
  parallel_chunks(
      n, kGrain,
      [&](int begin, int end, int chunk) {
        std::vector<Sample> samples;
        for (int i = begin; i < end; ++i)
          split_by_visibility(lines.polylines[static_cast<std::size_t>(i)], camera, depth, options,
                              samples, parts[static_cast<std::size_t>(chunk)]);
      },
      kParallelFrom);
  LineSet out;
  for (auto& part : parts)
    for (Polyline& p : part) out.polylines.push_back(std::move(p));
  project_lines(out, camera);
  return out;
}

LineSet extract_visible_lines(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                              const LineOptions& options) {
  return remove_hidden_lines(extract_lines(mesh, curv, camera, options), camera,
                             rasterize_depth(mesh, camera));
}

}  // namespace suiboku
