#include "core/base/huge_page_allocator.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

using namespace suiboku;

namespace {

// Installs the allocator for one test and puts OpenCV's own back after it.
struct HugePages : ::testing::Test {
  void SetUp() override { use_huge_pages_for_large_mats(); }
  void TearDown() override { use_huge_pages_for_large_mats(false); }
};

}  // namespace

TEST_F(HugePages, LargeMatsAreMappedOnTheirOwnAndGiveTheMappingBack) {
  const std::size_t before = huge_page_mapped_bytes();
  {
    cv::Mat big(1024, 1024, CV_32FC1);  // 4 MiB
    EXPECT_GE(huge_page_mapped_bytes(), before + big.total() * big.elemSize());
    EXPECT_EQ(huge_page_mapped_bytes() % (std::size_t{2} << 20), before % (std::size_t{2} << 20));
    cv::randu(big, -1.0f, 1.0f);
    const cv::Mat copy = big.clone();  // a second large Mat, same allocator
    EXPECT_EQ(cv::norm(big, copy, cv::NORM_INF), 0.0);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data) % 4096, 0u);  // page-aligned mapping
  }
  EXPECT_EQ(huge_page_mapped_bytes(), before);
}

TEST_F(HugePages, SmallMatsAndUserDataStayWithTheHeap) {
  const std::size_t before = huge_page_mapped_bytes();
  cv::Mat small(100, 100, CV_8UC1, cv::Scalar(7));
  EXPECT_EQ(huge_page_mapped_bytes(), before);
  EXPECT_EQ(cv::countNonZero(small == 7), 100 * 100);
  std::vector<float> user(1024 * 1024, 2.0f);  // 4 MiB the Mat does not own
  {
    cv::Mat wrapped(1024, 1024, CV_32FC1, user.data());
    EXPECT_EQ(huge_page_mapped_bytes(), before);
    wrapped += 1.0f;
  }
  EXPECT_EQ(user.front(), 3.0f);  // still ours, written through, not freed
}

TEST_F(HugePages, MatsOutliveTheSwitchBackToOpenCVsAllocator) {
  const std::size_t before = huge_page_mapped_bytes();
  cv::Mat big(2048, 1024, CV_8UC1, cv::Scalar(200));
  use_huge_pages_for_large_mats(false);
  cv::Mat other(2048, 1024, CV_8UC1, cv::Scalar(100));
  EXPECT_EQ(huge_page_mapped_bytes(), before + (std::size_t{2} << 20));  // only `big`
  EXPECT_EQ(cv::countNonZero(big == 200), 2048 * 1024);
  big.release();  // freed by the allocator that made it
  EXPECT_EQ(huge_page_mapped_bytes(), before);
}
