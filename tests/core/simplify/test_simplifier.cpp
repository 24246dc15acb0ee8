#include "core/simplify/simplifier.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/base/huge_page_allocator.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

const std::filesystem::path kModels = SUIBOKU_MODELS_DIR;
const std::filesystem::path kModel = kModels / "simplifier.onnx";

void expect_error_naming(const std::filesystem::path& model, const std::string& named,
                         const std::string& what) {
  try {
    Simplifier s(model);
    FAIL() << "loaded " << model;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(named), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

}  // namespace

// The training code stored the folded torch net's output for fixed inputs at two sizes. One Net
// must reproduce both, in either order: OpenCV 4.6 re-fuses batch norm into ConvTranspose when
// the input size changes, which this catches if the export ever keeps a BN node.
TEST(Simplifier, MatchesTheTrainingCodeAtTwoSizesOnOneNet) {
  const Simplifier net(kModel);
  for (const char* size : {"96x128", "160x120", "96x128"}) {
    const cv::Mat input =
        cv::imread((kModels / "simplifier_reference" / (std::string(size) + "_input.png")).string(),
                   cv::IMREAD_GRAYSCALE);
    const cv::Mat ref16 = cv::imread(
        (kModels / "simplifier_reference" / (std::string(size) + "_output.png")).string(),
        cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(input.empty());
    ASSERT_EQ(ref16.type(), CV_16UC1);
    cv::Mat ref;
    ref16.convertTo(ref, CV_32F, 1.0 / 65535.0);
    const cv::Mat out = net.run(input);
    ASSERT_EQ(out.size(), input.size());
    double worst = 0.0;
    cv::minMaxLoc(cv::abs(out - ref), nullptr, &worst);
    EXPECT_LT(worst, 2e-3) << size;
  }
}

TEST(Simplifier, AnySizeComesBackTheSameSizeAndTheSameBytes) {
  const Simplifier net(kModel);
  cv::Mat img(77, 101, CV_8UC1, cv::Scalar(255));
  cv::line(img, {5, 5}, {90, 70}, cv::Scalar(0), 2, cv::LINE_AA);
  const cv::Mat a = net.simplify(img), b = net.simplify(img);
  EXPECT_EQ(a.size(), img.size());
  EXPECT_EQ(a.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_EQ(cv::countNonZero((a != 0) & (a != 255)), 0);  // binary
  // Blank paper stays blank.
  const cv::Mat blank(64, 64, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(cv::countNonZero(net.simplify(blank) == 0), 0);
}

TEST(SimplifierErrors, MissingEmptyAndNonOnnxFilesNameThePath) {
  test::TempDir dir;
  expect_error_naming(dir.file("none.onnx"), "none.onnx", "no such file");
  expect_error_naming(dir.write("empty.onnx", ""), "empty.onnx", "empty file");
  expect_error_naming(dir.write("text.onnx", "this is not a protobuf, just words\n"), "text.onnx",
                      "not an ONNX model");
  // A valid model without its sidecar.
  std::filesystem::copy_file(kModel, dir.file("lonely.onnx"));
  expect_error_naming(dir.file("lonely.onnx"), "lonely.json", "no such file");
  std::filesystem::copy_file(kModel, dir.file("badside.onnx"));
  dir.write("badside.json", R"({"input_mean": 0.9})");
  expect_error_naming(dir.file("badside.onnx"), "input_std", "missing");
  dir.write("badside.json", R"({"input_mean": 0.9, "input_std": 0.1, "threshold": 7})");
  expect_error_naming(dir.file("badside.onnx"), "threshold", "(0, 1)");
}

// Models of the wrong shape (tests/data/onnx/make_bad_models.py) are refused when loaded, by path
// and what is wrong, never read past their output or painted as ink.
TEST(SimplifierErrors, OutputShapeChannelsAndFinitenessAreChecked) {
  const std::filesystem::path bad = SUIBOKU_TEST_DATA_DIR "/onnx";
  expect_error_naming(bad / "half_size.onnx", "half_size.onnx", "1x1x8x8");
  expect_error_naming(bad / "two_channels.onnx", "two_channels.onnx", "1x2x16x16");
  expect_error_naming(bad / "not_finite.onnx", "not_finite.onnx", "not finite");
  expect_error_naming(bad / "three_channels_in.onnx", "three_channels_in.onnx",
                      "cannot run on a 1-channel");
}

// The app mains run the network with large buffers on huge pages (core/base/huge_page_allocator):
// the output must be the same floats as with OpenCV's own allocator.
TEST(Simplifier, HugePagesChangeNoOutput) {
  cv::Mat drawing(600, 520, CV_8UC1, cv::Scalar(255));
  cv::circle(drawing, {260, 300}, 180, cv::Scalar(0), 3, cv::LINE_AA);
  cv::line(drawing, {120, 80}, {420, 520}, cv::Scalar(60), 2, cv::LINE_AA);
  const cv::Mat plain = Simplifier(kModel).run(drawing);
  use_huge_pages_for_large_mats();
  const std::size_t before = huge_page_mapped_bytes();
  cv::Mat huge;
  {
    const Simplifier net(kModel);
    huge = net.run(drawing);
    EXPECT_GT(huge_page_mapped_bytes(), before);  // the blobs did go to the mappings
  }
  use_huge_pages_for_large_mats(false);
  ASSERT_EQ(plain.size(), huge.size());
  EXPECT_EQ(cv::norm(plain, huge, cv::NORM_INF), 0.0);
}
