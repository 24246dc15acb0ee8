#include "core/base/huge_page_allocator.hpp"

#include <sys/mman.h>

#include <atomic>
#include <opencv2/core.hpp>
#include <opencv2/core/mat.hpp>

namespace suiboku {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
std::atomic<std::size_t> g_mapped{0};

std::size_t mapping_size(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// OpenCV's StdMatAllocator, with large buffers mapped on their own.
class HugePageMatAllocator final : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, size_t* step,
                         cv::AccessFlag, cv::UMatUsageFlags) const override {
    size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step) {
        if (data0 && step[i] != cv::Mat::AUTO_STEP) {
          CV_Assert(total <= step[i]);
          total = step[i];
        } else {
          step[i] = total;
        }
      }
      total *= static_cast<size_t>(sizes[i]);
    }
    auto* u = new cv::UMatData(this);
    u->size = total;
    if (data0) {
      u->data = u->origdata = static_cast<uchar*>(data0);
      u->flags |= cv::UMatData::USER_ALLOCATED;
    } else {
      u->data = u->origdata = allocate_bytes(total);
    }
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override {
    return u != nullptr;
  }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    CV_Assert(u->urefcount == 0 && u->refcount == 0);
    if (!(u->flags & cv::UMatData::USER_ALLOCATED)) release_bytes(u->origdata, u->size);
    delete u;
  }

 private:
  static uchar* allocate_bytes(std::size_t bytes) {
    if (bytes < kHugePageMinBytes) return static_cast<uchar*>(cv::fastMalloc(bytes));
    const std::size_t n = mapping_size(bytes);
    void* p = mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) CV_Error(cv::Error::StsNoMem, "out of memory for an image buffer");
    madvise(p, n, MADV_HUGEPAGE);  // advice only: without THP the mapping is just pages
    g_mapped += n;
    return static_cast<uchar*>(p);
  }

  static void release_bytes(uchar* p, std::size_t bytes) {
    if (!p) return;
    if (bytes < kHugePageMinBytes) {
      cv::fastFree(p);
      return;
    }
    const std::size_t n = mapping_size(bytes);
    munmap(p, n);
    g_mapped -= n;
  }
};

}  // namespace

void use_huge_pages_for_large_mats(bool on) {
  static HugePageMatAllocator allocator;  // lives as long as any Mat it made
  cv::Mat::setDefaultAllocator(on ? &allocator : cv::Mat::getStdAllocator());
}

std::size_t huge_page_mapped_bytes() {
  return g_mapped.load();
}

}  // namespace suiboku
