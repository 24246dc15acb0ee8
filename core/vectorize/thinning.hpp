// Thinning: Zhang & Suen's parallel thinning (CACM 27(3), 1984) of a binary image to a skeleton
// one pixel wide — the first step of vectorization (paper §IV.C).
//
//   in:  CV_8UC1, non-zero = ink
//   out: CV_8UC1, 255 on the skeleton, 0 elsewhere; the same pixels cv::ximgproc::thinning
//        (THINNING_ZHANGSUEN) gives, border rows and columns left as they are
//
// Why not call OpenCV's: in 4.6 it scans every pixel of the image in each sub-iteration
// (120–240 ms on a 1024² drawing here); this visits only the ink, whose pixels are a few percent
// of the image, and so meets the vectorizer's 30 ms budget. tests/core/vectorize/test_thinning.cpp
// checks the two agree pixel for pixel.
#pragma once

#include <opencv2/core.hpp>

namespace suiboku {

cv::Mat thin_zhang_suen(const cv::Mat& binary);

}  // namespace suiboku
