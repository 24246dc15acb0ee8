#include "ui/image_convert.hpp"

#include <opencv2/imgproc.hpp>

namespace suiboku::ui {

QImage to_qimage(const cv::Mat& m) {
  if (m.empty()) return {};
  if (m.type() == CV_8UC1)
    return QImage(m.data, m.cols, m.rows, static_cast<qsizetype>(m.step), QImage::Format_Grayscale8)
        .copy();
  cv::Mat rgb;
  cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step),
                QImage::Format_RGB888)
      .copy();
}

}  // namespace suiboku::ui
