#include "core/simplify/simplifier.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/base/error.hpp"
#include "core/io/json_fields.hpp"

namespace suiboku {

struct Simplifier::Net {
  mutable cv::dnn::Net net;  // forward() is not const in OpenCV
  std::string path;          // the model file, for messages
};

std::filesystem::path simplifier_sidecar(const std::filesystem::path& model) {
  std::filesystem::path p = model;
  p.replace_extension(".json");
  return p;
}

namespace {

void check_readable(const std::filesystem::path& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw file_error(path.string(), std::string("no such file (") + what + ")");
  if (!std::filesystem::is_regular_file(path, ec))
    throw file_error(path.string(), std::string("not a regular file (") + what + ")");
  if (std::filesystem::file_size(path, ec) == 0)
    throw file_error(path.string(), std::string("empty file, not ") + what);
}

// The network must answer one finite channel of the input's size (1×1×H×W floats): anything
// else would be read past its end or painted as ink.
void check_output(const cv::Mat& out, int H, int W, const std::string& model) {
  std::ostringstream shape;
  for (int d = 0; d < out.dims; ++d) shape << (d ? "x" : "") << out.size[d];
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1 || out.size[2] != H ||
      out.size[3] != W || out.depth() != CV_32F)
    throw file_error(model, "the model's output is " + shape.str() + " for a 1x1x" +
                                std::to_string(H) + "x" + std::to_string(W) +
                                " input; it must be one float channel of the input's size");
  if (!cv::checkRange(out))
    throw file_error(model, "the model's output has values that are not finite (NaN or inf)");
}

}  // namespace

Simplifier::Simplifier(const std::filesystem::path& model) : net_(std::make_unique<Net>()) {
  check_readable(model, "an ONNX model");
  net_->path = model.string();
  try {
    net_->net = cv::dnn::readNetFromONNX(model.string());
  } catch (const cv::Exception& e) {
    throw file_error(model.string(), std::string("not an ONNX model OpenCV can load: ") + e.msg);
  }
  if (net_->net.empty()) throw file_error(model.string(), "not an ONNX model OpenCV can load");
  net_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);

  const std::filesystem::path sidecar = simplifier_sidecar(model);
  check_readable(sidecar, "the model's JSON sidecar");
  std::ifstream in(sidecar);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = parse_json_document(text.str(), sidecar.string());
  for (const char* key : {"input_mean", "input_std"})
    if (!j.is_object() || !j.contains(key) || !j[key].is_number() ||
        !std::isfinite(j[key].get<double>()))
      throw field_error(sidecar.string(), key, "missing or not a finite number");
  mean_ = j["input_mean"].get<float>();
  std_ = j["input_std"].get<float>();
  if (!(std_ > 0.0f)) throw field_error(sidecar.string(), "input_std", "must be > 0");
  if (j.contains("threshold")) {
    if (!j["threshold"].is_number() ||
        !(j["threshold"].get<double>() > 0.0 && j["threshold"].get<double>() < 1.0))
      throw field_error(sidecar.string(), "threshold", "must be a number in (0, 1)");
    threshold_ = j["threshold"].get<float>();
  }
  run(cv::Mat(16, 16, CV_8UC1, cv::Scalar(255)));  // a model of the wrong shape fails here, fast
}

Simplifier::~Simplifier() = default;

cv::Mat Simplifier::run(const cv::Mat& gray) const {
  CV_Assert(gray.type() == CV_8UC1 && !gray.empty());
  const int h = gray.rows, w = gray.cols;
  const int H = (h + 7) / 8 * 8, W = (w + 7) / 8 * 8;
  cv::Mat padded;
  cv::copyMakeBorder(gray, padded, 0, H - h, 0, W - w, cv::BORDER_CONSTANT, cv::Scalar(255));
  // (x/255 − mean)/std = (x − 255·mean) · 1/(255·std)
  const cv::Mat blob =
      cv::dnn::blobFromImage(padded, 1.0 / (255.0 * std_), cv::Size(), cv::Scalar(255.0 * mean_));
  cv::Mat out;
  try {
    net_->net.setInput(blob);
    out = net_->net.forward();
  } catch (const cv::Exception& e) {
    throw file_error(net_->path, "the model cannot run on a 1-channel " + std::to_string(W) + "x" +
                                     std::to_string(H) + " image: " + e.err);
  }
  check_output(out, H, W, net_->path);
  const cv::Mat plane(H, W, CV_32FC1, const_cast<float*>(out.ptr<float>()));
  return plane(cv::Rect(0, 0, w, h)).clone();
}

cv::Mat Simplifier::simplify(const cv::Mat& gray, float threshold) const {
  const cv::Mat out = run(gray);
  cv::Mat binary(out.size(), CV_8UC1);
  for (int y = 0; y < out.rows; ++y) {
    const float* src = out.ptr<float>(y);
    unsigned char* dst = binary.ptr<unsigned char>(y);
    for (int x = 0; x < out.cols; ++x) dst[x] = src[x] < threshold ? 0 : 255;
  }
  return binary;
}

}  // namespace suiboku
