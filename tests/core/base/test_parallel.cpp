#include "core/base/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

using namespace suiboku;

TEST(Parallel, ChunksDependOnTheGrainOnly) {
  EXPECT_EQ(chunk_count(0, 10), 0);
  EXPECT_EQ(chunk_count(1, 10), 1);
  EXPECT_EQ(chunk_count(10, 10), 1);
  EXPECT_EQ(chunk_count(11, 10), 2);
}

TEST(Parallel, EveryIndexOnceWithItsChunk) {
  const int saved = cv::getNumThreads();
  for (int threads : {1, 2, 4}) {
    cv::setNumThreads(threads);
    const int n = 1003, grain = 50;
    std::vector<std::atomic<int>> seen(n);
    std::vector<int> chunk_of(n, -1);
    parallel_chunks(n, grain, [&](int begin, int end, int chunk) {
      EXPECT_EQ(begin, chunk * grain);
      EXPECT_LE(end - begin, grain);
      for (int i = begin; i < end; ++i) {
        ++seen[static_cast<std::size_t>(i)];
        chunk_of[static_cast<std::size_t>(i)] = chunk;
      }
    });
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(seen[static_cast<std::size_t>(i)].load(), 1) << i;
      EXPECT_EQ(chunk_of[static_cast<std::size_t>(i)], i / grain) << i;
    }
  }
  cv::setNumThreads(saved);
}
