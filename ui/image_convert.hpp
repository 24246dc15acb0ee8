// OpenCV images as Qt images for painting (deep copies: the QImage owns its pixels).
//   CV_8UC1 → Format_Grayscale8, CV_8UC3 (BGR) → Format_RGB888
#pragma once

#include <QImage>
#include <opencv2/core.hpp>

namespace suiboku::ui {

QImage to_qimage(const cv::Mat& image);

}  // namespace suiboku::ui
