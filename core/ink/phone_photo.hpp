// A sheet of paper as a phone would photograph it (the calibration's measuring code is
// tested on photos nobody took): the paper lying on a table, seen by a pinhole camera tilted
// away from straight above, under uneven light, slightly out of focus, with sensor noise. The
// JPEG compression is the writer's (core/io/image_io.hpp's write_jpeg).
//
//   camera     principal point at the frame's centre, square pixels, horizontal field of view
//              fov_deg; it looks at the sheet's centre, tilted by tilt_deg about the in-plane axis
//              at tilt_axis_deg (0: the image's x axis — the sheet's top recedes), turned by
//              roll_deg about its own axis, as far away as makes the sheet fill `fill` of the frame
//   light      a linear fall-off of light_gradient across the frame towards light_direction_deg,
//              and vignetting (vignette × r², r = 1 at the frame's corners)
//   blur, noise  Gaussian σ in photo pixels, and in grey levels
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace suiboku {

struct PhonePhotoOptions {
  double tilt_deg = 12.0;
  double tilt_axis_deg = 30.0;
  double roll_deg = 3.0;
  double fov_deg = 66.0;
  double fill = 0.85;
  cv::Size size{2000, 1500};
  double light_gradient = 0.25;
  double light_direction_deg = -40.0;
  double vignette = 0.15;
  double blur_px = 1.2;
  double noise = 3.0;
  cv::Vec3d table_bgr{62, 84, 104};  // a wooden table round the sheet
  std::uint64_t seed = 1;
};

struct PhonePhoto {
  cv::Mat image;               // CV_8UC3, options.size
  cv::Matx33d paper_to_photo;  // the homography from paper pixels to photo pixels
};

// `paper`: CV_8UC3, the sheet seen from straight above (core/ink/ink_painting.hpp).
PhonePhoto phone_photo(const cv::Mat& paper, const PhonePhotoOptions& options = {});

}  // namespace suiboku
