#include "core/vectorize/thinning.hpp"

#include <vector>

#include "core/base/error.hpp"

namespace suiboku {

cv::Mat thin_zhang_suen(const cv::Mat& binary) {
  if (binary.type() != CV_8UC1) throw Error("thinning needs a CV_8UC1 image");
  cv::Mat img = binary != 0;  // 255 / 0, a private copy
  const int rows = img.rows, cols = img.cols;
  if (rows < 3 || cols < 3) return img;
  const int step = static_cast<int>(img.step);
  uchar* data = img.data;

  // The pixels that may still be removed: ink off the border.
  std::vector<int> active;
  for (int y = 1; y + 1 < rows; ++y)
    for (int x = 1; x + 1 < cols; ++x)
      if (data[y * step + x]) active.push_back(y * step + x);

  // Neighbour offsets p2..p9, clockwise from north.
  const int off[8] = {-step, -step + 1, 1, step + 1, step, step - 1, -1, -step - 1};
  std::vector<int> removed;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      removed.clear();
      std::size_t kept = 0;
      for (const int i : active) {
        int p[8];
        int b = 0;
        for (int k = 0; k < 8; ++k) b += p[k] = data[i + off[k]] != 0;
        int a = 0;
        for (int k = 0; k < 8; ++k) a += !p[k] && p[(k + 1) % 8];
        // p2 p4 p6 / p4 p6 p8 in the first sub-iteration, p2 p4 p8 / p2 p6 p8 in the second.
        const bool m1 = pass == 0 ? p[0] && p[2] && p[4] : p[0] && p[2] && p[6];
        const bool m2 = pass == 0 ? p[2] && p[4] && p[6] : p[0] && p[4] && p[6];
        if (a == 1 && b >= 2 && b <= 6 && !m1 && !m2)
          removed.push_back(i);
        else
          active[kept++] = i;
      }
      active.resize(kept);
      // Parallel: every decision of the sub-iteration saw the image as it was at its start.
      for (const int i : removed) data[i] = 0;
      changed = changed || !removed.empty();
    }
  }
  return img;
}

}  // namespace suiboku
