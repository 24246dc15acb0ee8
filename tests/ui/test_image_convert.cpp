// OpenCV images as Qt images (ui/image_convert.hpp): grey stays grey, BGR becomes RGB, any row
// stride is honoured, and the QImage owns its pixels.
#include <QTest>
#include <opencv2/core.hpp>

#include "ui/image_convert.hpp"

using namespace suiboku::ui;

class ImageConvertTest : public QObject {
  Q_OBJECT

 private slots:
  void greyPixelsKeepTheirValues() {
    cv::Mat grey(3, 4, CV_8UC1);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) grey.at<uchar>(y, x) = static_cast<uchar>(10 * y + x);
    const QImage q = to_qimage(grey);
    QCOMPARE(q.format(), QImage::Format_Grayscale8);
    QCOMPARE(q.size(), QSize(4, 3));
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) QCOMPARE(qGray(q.pixel(x, y)), 10 * y + x);
  }

  void bgrBecomesRgb() {
    cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
    bgr.at<cv::Vec3b>(0, 0) = {255, 0, 0};   // blue, in OpenCV's order
    bgr.at<cv::Vec3b>(0, 1) = {0, 255, 0};   // green
    bgr.at<cv::Vec3b>(1, 0) = {0, 0, 255};   // red
    bgr.at<cv::Vec3b>(1, 1) = {10, 20, 30};  // B 10, G 20, R 30
    const QImage q = to_qimage(bgr);
    QCOMPARE(q.format(), QImage::Format_RGB888);
    QCOMPARE(q.pixelColor(0, 0), QColor(0, 0, 255));
    QCOMPARE(q.pixelColor(1, 0), QColor(0, 255, 0));
    QCOMPARE(q.pixelColor(0, 1), QColor(255, 0, 0));
    QCOMPARE(q.pixelColor(1, 1), QColor(30, 20, 10));
  }

  void aRegionOfALargerImageConvertsRowByRow() {
    // A 3 × 2 window of a 7-wide image: its rows are 7 bytes apart, not 3.
    cv::Mat big(5, 7, CV_8UC1);
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 7; ++x) big.at<uchar>(y, x) = static_cast<uchar>(7 * y + x);
    const QImage q = to_qimage(big(cv::Rect(2, 1, 3, 2)));
    QCOMPARE(q.size(), QSize(3, 2));
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) QCOMPARE(qGray(q.pixel(x, y)), 7 * (y + 1) + x + 2);
  }

  void theImageIsACopyAndEmptyIsNull() {
    cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(50));
    cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(1, 2, 3));
    const QImage g = to_qimage(grey), c = to_qimage(bgr);
    grey.setTo(200);
    bgr.setTo(cv::Scalar(200, 200, 200));
    grey.release();
    bgr.release();
    QCOMPARE(qGray(g.pixel(1, 1)), 50);
    QCOMPARE(c.pixelColor(1, 1), QColor(3, 2, 1));
    QVERIFY(to_qimage(cv::Mat()).isNull());
  }
};

QTEST_MAIN(ImageConvertTest)
#include "test_image_convert.moc"
