// Data-parallel loops over the cores (OpenCV's thread pool, cv::parallel_for_), with results that
// do not depend on the number of threads: [0, n) is cut into chunks by `grain` alone, each chunk
// is handed to one call of fn(begin, end, chunk), and callers that collect output per chunk and
// join the chunks in chunk order get exactly the serial loop's output.
#pragma once

#include <opencv2/core/utility.hpp>

#include <algorithm>

namespace suiboku {

// Chunks of `grain` items (the last may be shorter); at least one chunk when n > 0.
inline int chunk_count(int n, int grain) {
  return n <= 0 ? 0 : (n + grain - 1) / grain;
}

// Calls fn(begin, end, chunk) for every chunk of [0, n), in parallel when n ≥ parallel_from (a
// loop too small for its chunks to outweigh the hand-over to another thread stays serial), in
// chunk order otherwise;
// returns when all are done. fn must only write what its own chunk owns.
template <typename Fn>
void parallel_chunks(int n, int grain, const Fn& fn, int parallel_from = 0) {
  const int chunks = chunk_count(n, grain);
  const auto run = [&](int c) { fn(c * grain, std::min(n, (c + 1) * grain), c); };
  if (chunks == 1 || n < parallel_from || cv::getNumThreads() <= 1) {
    for (int c = 0; c < chunks; ++c) run(c);
    return;
  }
  cv::parallel_for_(cv::Range(0, chunks), [&](const cv::Range& r) {
    for (int c = r.start; c < r.end; ++c) run(c);
  });
}

}  // namespace suiboku
