#include "core/vectorize/vectorize.hpp"

#include "core/base/error.hpp"
#include "core/vectorize/thinning.hpp"

namespace suiboku {

Vectorization::Vectorization(const cv::Mat& drawing, const VectorizeOptions& options) {
  if (drawing.empty() || drawing.type() != CV_8UC1)
    throw Error("vectorize needs a non-empty 8-bit grayscale image");
  const cv::Mat skeleton = thin_zhang_suen(drawing < 128);
  for (PixelChain& pc : trace_skeleton(skeleton, options.skeleton)) {
    Chain chain;
    chain.closed = pc.closed;
    chain.points.reserve(pc.pixels.size());
    for (const Eigen::Vector2i& p : pc.pixels)
      chain.points.emplace_back(static_cast<float>(p.x()) + 0.5f, static_cast<float>(p.y()) + 0.5f);
    if (polyline_length({chain.points, chain.closed}) < options.min_length_px) continue;
    chain.candidates = corner_candidates(chain.points, chain.closed, options.corners);
    chains_.push_back(std::move(chain));
  }
}

std::vector<Polyline2D> Vectorization::split(float mu) const {
  std::vector<Polyline2D> out;
  for (const Chain& chain : chains_) {
    const std::vector<int> corners = select_corners(chain.candidates, mu);
    const auto piece = [&](int from, int to) {  // points from..to, wrapping on loops
      Polyline2D line;
      const int n = static_cast<int>(chain.points.size());
      for (int i = from;; i = (i + 1) % n) {
        line.points.push_back(chain.points[static_cast<std::size_t>(i)]);
        if (i == to && line.points.size() > 1) break;
      }
      return line;
    };
    if (corners.empty()) {
      out.push_back({chain.points, chain.closed});
    } else if (chain.closed) {
      // A loop opens at its corners: piece k runs from corner k to corner k + 1.
      for (std::size_t k = 0; k < corners.size(); ++k)
        out.push_back(piece(corners[k], corners[(k + 1) % corners.size()]));
    } else {
      int from = 0;
      for (const int c : corners) {
        out.push_back(piece(from, c));
        from = c;
      }
      out.push_back(piece(from, static_cast<int>(chain.points.size()) - 1));
    }
  }
  return out;
}

std::vector<Polyline2D> vectorize(const cv::Mat& drawing, const VectorizeOptions& options) {
  return Vectorization(drawing, options).split(options.mu);
}

}  // namespace suiboku
