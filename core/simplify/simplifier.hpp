// Simplifier: the contour-simplification CNN (paper §IV.B, after Simo-Serra et al. 2016) run
// through OpenCV DNN. The network (models/simplifier.onnx, trained by models/train/train.py,
// card in models/simplifier.md) maps a rough line drawing to a clean one.
//
//   in:  CV_8UC1 drawing, any size (white paper 255, black ink 0)
//   out: CV_32FC1 of the same size in [0, 1] (run), or CV_8UC1 binary 0 / 255 (simplify)
//
// The image is padded with white to multiples of 8 (three stride-2 stages), normalised with the
// training set's mean and std (read from the model's sidecar JSON, MODEL with extension .json),
// run, and cropped back. Loading is the expensive part: keep one Simplifier per process.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>

#include "core/base/option_spec.hpp"

namespace suiboku {

// The ink threshold on the network's output (core/base/option_spec.hpp).
inline constexpr OptionSpec kSimplifierThresholdOption{
    .key = "threshold",
    .flag = "--threshold",
    .value_name = "T",
    .range = {0, 1, 0.5, 100},
    .default_text = "the model's own",
    .help = "ink where the simplifier's output is below T (default: the model's own)"};

class Simplifier {
 public:
  // Throws Error naming the file when the model or its sidecar is missing, empty or invalid.
  explicit Simplifier(const std::filesystem::path& model);
  ~Simplifier();
  Simplifier(const Simplifier&) = delete;
  Simplifier& operator=(const Simplifier&) = delete;

  cv::Mat run(const cv::Mat& gray) const;
  // Ink where the network's output is below `threshold`; without one, the model's own (chosen on
  // its validation split, stored in the sidecar; 0.5 when the sidecar has none).
  cv::Mat simplify(const cv::Mat& gray) const { return simplify(gray, threshold_); }
  cv::Mat simplify(const cv::Mat& gray, float threshold) const;

  float input_mean() const { return mean_; }
  float input_std() const { return std_; }
  float threshold() const { return threshold_; }

 private:
  struct Net;
  std::unique_ptr<Net> net_;
  float mean_ = 0.0f, std_ = 1.0f, threshold_ = 0.5f;
};

// The sidecar of a model file: the same path with the extension .json.
std::filesystem::path simplifier_sidecar(const std::filesystem::path& model);

}  // namespace suiboku
