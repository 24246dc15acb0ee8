#include "core/calibration/sheet_measure.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "core/base/error.hpp"
#include "core/base/fixed_text.hpp"
#include "core/robot/brush_lag.hpp"
#include "core/vectorize/thinning.hpp"

namespace suiboku {
namespace {

constexpr double kDegree = M_PI / 180.0;
// Less growth over the whole sheet than this is the measuring's scatter (hundredths of a mm),
// not a brush that widens.
constexpr double kMinWidthGrowthMm = 0.2;

// Grey levels divided by the paper's brightness there (a smoothed maximum filter): paper ≈ 1, ink
// well below, whatever the light.
cv::Mat normalised(const cv::Mat& photo) {
  cv::Mat gray;
  if (photo.channels() == 3)
    cv::cvtColor(photo, gray, cv::COLOR_BGR2GRAY);
  else
    gray = photo;
  cv::Mat g;
  gray.convertTo(g, CV_32F);
  const int down = 4;
  cv::Mat small;
  cv::resize(g, small, cv::Size(std::max(1, g.cols / down), std::max(1, g.rows / down)), 0, 0,
             cv::INTER_AREA);
  const int k = std::max(3, std::min(small.rows, small.cols) / 10) | 1;
  cv::dilate(small, small, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  cv::GaussianBlur(small, small, cv::Size(), k / 4.0);
  cv::Mat bg;
  cv::resize(small, bg, g.size(), 0, 0, cv::INTER_LINEAR);
  cv::max(bg, 1.0, bg);
  return g / bg;
}

struct Blob {
  cv::Point2d centre;
  double radius_px = 0.0, area = 0.0;
  bool touches_border = false, round = false;
  cv::Rect box;
};

// Connected ink components with their inscribed radius; round ones may be marks.
std::vector<Blob> ink_blobs(const cv::Mat& norm) {
  cv::Mat ink = norm < 0.55, labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(ink, labels, stats, centroids, 8, CV_32S);
  cv::Mat dist;
  cv::distanceTransform(ink, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<Blob> blobs;
  const double image_area = static_cast<double>(norm.total());
  for (int i = 1; i < n; ++i) {
    Blob b;
    b.area = stats.at<int>(i, cv::CC_STAT_AREA);
    b.box = {stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
             stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)};
    if (b.area < 30 || b.area > 0.05 * image_area) continue;  // fibres; the table round the sheet
    b.touches_border =
        b.box.x == 0 || b.box.y == 0 || b.box.br().x >= norm.cols || b.box.br().y >= norm.rows;
    double peak = 0.0;
    cv::Mat mask = labels(b.box) == i;
    cv::minMaxLoc(dist(b.box), nullptr, &peak, nullptr, nullptr, mask);
    b.radius_px = peak;
    // The centre of the disc, not of the brush's tail: the pixels deep inside it.
    const cv::Mat core = mask & (dist(b.box) >= 0.5 * peak);
    const cv::Moments m = cv::moments(core, true);
    b.centre = m.m00 > 0 ? cv::Point2d(b.box.x + m.m10 / m.m00, b.box.y + m.m01 / m.m00)
                         : cv::Point2d(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    const double ratio = b.area / (M_PI * peak * peak);
    b.round = peak >= 3.0 && ratio > 0.7 && ratio < 2.5;  // a dab, its tail, seen aslant
    blobs.push_back(b);
  }
  return blobs;
}

// The 10 %–90 % width of the mark's edge, in photo pixels (the mean over 16 rays).
double edge_width_px(const cv::Mat& norm, const Blob& b) {
  double sum = 0.0;
  int rays = 0;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * M_PI * k / 16.0;
    std::vector<float> profile;
    for (double r = 0.3 * b.radius_px; r <= 2.0 * b.radius_px + 8.0; r += 0.25) {
      const cv::Point2f p(static_cast<float>(b.centre.x + r * std::cos(a)),
                          static_cast<float>(b.centre.y + r * std::sin(a)));
      if (p.x < 0 || p.y < 0 || p.x >= norm.cols - 1 || p.y >= norm.rows - 1) break;
      cv::Mat v;
      cv::getRectSubPix(norm, {1, 1}, p, v);
      profile.push_back(v.at<float>(0, 0));
    }
    if (profile.size() < 8) continue;
    const float lo = *std::min_element(profile.begin(), profile.end()),
                hi = *std::max_element(profile.begin(), profile.end());
    const auto first_above = [&](float level) {
      for (std::size_t i = 0; i < profile.size(); ++i)
        if (profile[i] >= level) return static_cast<double>(i) * 0.25;
      return static_cast<double>(profile.size()) * 0.25;
    };
    sum += first_above(lo + 0.9f * (hi - lo)) - first_above(lo + 0.1f * (hi - lo));
    ++rays;
  }
  return rays ? sum / rays : 0.0;
}

// "top-left", "top-left and top-right", "top-left, top-right and bottom-left".
std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return s;
}

// A mark named by where it is on the sheet: "the top-right registration mark".
std::string the_mark(const std::string& position) {
  return "the " + position + " registration mark";
}

}  // namespace

namespace {

// Where the one missing mark would be: the parallelogram the other three span.
cv::Point2d predicted(const std::vector<std::optional<Blob>>& found, std::size_t i) {
  const auto at = [&](std::size_t k) { return found[(i + k) % 4]->centre; };
  return at(1) + at(3) - at(2);
}

[[noreturn]] void refuse_missing(const std::vector<std::optional<Blob>>& found,
                                 const std::vector<Blob>& blobs, const CalibrationSheet& sheet,
                                 const cv::Size& size, double tol) {
  std::vector<std::string> missing;
  std::size_t which = 0;
  for (std::size_t i = 0; i < 4; ++i)
    if (!found[i]) {
      missing.push_back(sheet.marks[i].name);
      which = i;
    }
  if (missing.size() > 1)
    throw Error("the " + joined(missing) +
                " registration marks are not found (a blank photo, the marks covered or cut "
                "off, or not a calibration sheet?)");
  const std::string& name = missing.front();
  const cv::Point2d p = predicted(found, which);
  if (p.x < 0 || p.y < 0 || p.x >= size.width || p.y >= size.height)
    throw Error(the_mark(name) + " is outside the photo (cut off): take the whole sheet in");
  for (const Blob& b : blobs)
    if (b.touches_border && cv::norm(b.centre - p) < tol + b.radius_px)
      throw Error(the_mark(name) + " is cut off by the photo's edge");
  throw Error(the_mark(name) + " is not found where the other three put it (covered?)");
}

std::vector<FoundMark> find_marks(const cv::Mat& norm, const CalibrationSheet& sheet,
                                  const MeasureOptions& o) {
  std::vector<Blob> blobs = ink_blobs(norm);
  // Specks (a probe's touch, paper fibres) are not marks and do not bound the sheet: a sixth of
  // the largest round blob's radius at least (a mark's is a third of the widest stroke's or more).
  double largest = 0.0;
  for (const Blob& b : blobs)
    if (b.round && !b.touches_border) largest = std::max(largest, b.radius_px);
  std::erase_if(blobs, [&](const Blob& b) { return b.radius_px < largest / 6.0; });
  // The ink's extreme points towards the four corners: the marks, where they are.
  const cv::Point2d dir[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  cv::Point2d extreme[4];
  double reach[4] = {-1e300, -1e300, -1e300, -1e300};
  cv::Rect extent;
  for (const Blob& b : blobs) {
    if (b.touches_border) continue;
    extent = extent.area() ? (extent | b.box) : b.box;
    for (int i = 0; i < 4; ++i)
      if (const double r = dir[i].dot(b.centre) + std::sqrt(2.0) * b.radius_px; r > reach[i]) {
        reach[i] = r;
        extreme[i] = b.centre;
      }
  }
  std::vector<std::optional<Blob>> found(4);
  const double tol = 0.1 * std::hypot(extent.width, extent.height);
  for (std::size_t i = 0; extent.area() && i < 4; ++i) {
    double best = tol;
    for (const Blob& b : blobs) {
      const double d = cv::norm(b.centre - extreme[i]);
      if (b.round && !b.touches_border && d < best) {
        best = d;
        found[i] = b;
      }
    }
  }
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      if (found[i] && found[j] && cv::norm(found[i]->centre - found[j]->centre) < 1e-9)
        found[j].reset();  // one blob near two corners: a sliver of a sheet
  if (std::any_of(found.begin(), found.end(), [](const auto& f) { return !f; }))
    refuse_missing(found, blobs, sheet, norm.size(), tol);
  // Photo pixels per sheet millimetre, from the marks' spacing.
  double scale = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    scale += 0.25 * cv::norm(found[i]->centre - found[j]->centre) /
             (sheet.marks[i].centre_mm - sheet.marks[j].centre_mm).norm();
  }
  std::vector<FoundMark> marks;
  for (std::size_t i = 0; i < 4; ++i) {
    const Blob& b = *found[i];
    FoundMark m{sheet.marks[i].name, b.centre, b.radius_px / scale, edge_width_px(norm, b) / scale};
    if (m.edge_mm > o.max_edge_mm)
      throw Error(the_mark(m.name) + " is blurred: its edge is " + fixed_text(m.edge_mm) +
                  " mm wide (at most " + fixed_text(o.max_edge_mm) +
                  "); hold the phone still and focus");
    marks.push_back(m);
  }
  return marks;
}

}  // namespace

double homography_tilt_deg(const cv::Matx33d& h, const cv::Point2d& centre) {
  const cv::Matx33d t(1, 0, -centre.x, 0, 1, -centre.y, 0, 0, 1);
  const cv::Matx33d g = t * h;
  const double a1 = g(0, 0), b1 = g(1, 0), c1 = g(2, 0), a2 = g(0, 1), b2 = g(1, 1), c2 = g(2, 1);
  // r1 ⟂ r2 and |r1| = |r2| for r = K⁻¹h with K = diag(f, f, 1): linear in u = 1 / f².
  const double p1 = a1 * a2 + b1 * b2, q1 = -c1 * c2;
  const double p2 = a1 * a1 + b1 * b1 - a2 * a2 - b2 * b2, q2 = c2 * c2 - c1 * c1;
  const double u = (p1 * q1 + p2 * q2) / (p1 * p1 + p2 * p2);
  if (!(u > 0.0) || !std::isfinite(u)) return 0.0;  // affine: seen from straight above
  const double f = 1.0 / std::sqrt(u);
  const cv::Vec3d r1 = cv::normalize(cv::Vec3d(a1 / f, b1 / f, c1)),
                  r2 = cv::normalize(cv::Vec3d(a2 / f, b2 / f, c2));
  const cv::Vec3d n = r1.cross(r2);
  return std::acos(std::min(1.0, std::abs(n[2]) / cv::norm(n))) / kDegree;
}

LagFit fit_lag(const std::vector<LagMeasure>& lags) {
  if (lags.empty()) throw Error("no lag strokes to fit");
  double n = 0, sd = 0, sl = 0, sdd = 0, sdl = 0;
  for (const LagMeasure& l : lags) {
    n += 1;
    sd += l.descent_mm;
    sl += l.lag_mm;
    sdd += l.descent_mm * l.descent_mm;
    sdl += l.descent_mm * l.lag_mm;
  }
  LagFit f;
  const double var = sdd - sd * sd / n;
  f.lag_per_mm = var > 1e-12 ? (sdl - sd * sl / n) / var : 0.0;
  f.lag_mm = (sl - f.lag_per_mm * sd) / n;
  double ss = 0.0;
  for (const LagMeasure& l : lags) {
    const double r = l.lag_mm - (f.lag_mm + f.lag_per_mm * l.descent_mm);
    ss += r * r;
  }
  f.rms_mm = std::sqrt(ss / n);
  return f;
}

Calibration measured_calibration(const CalibrationSheet& sheet, const SheetMeasurement& m) {
  Calibration c = sheet.calibration;
  if (!m.lags.empty()) {
    c.lag.lag_mm = m.lag.lag_mm;
    c.lag.lag_per_mm = m.lag.lag_per_mm;
    c.lag.relax_ratio = m.lag.relax_ratio;
  }
  if (sheet.strokes.empty()) return c;  // a lag sheet: the widths as calibrated
  c.descent_table.clear();
  for (const StrokeMeasure& s : m.strokes)
    if (c.descent_table.empty() || (s.descent_mm > c.descent_table.back().descent_mm &&
                                    s.width_mm > c.descent_table.back().width_mm))
      c.descent_table.push_back({s.descent_mm, s.width_mm});
  if (c.descent_table.size() < 2)
    throw Error("fewer than two strokes grow wider with the descent: no fit");
  // Widths that differ by no more than the measuring's own scatter are one width: a brush that
  // does not widen with the descent has no width law to calibrate.
  const auto [narrowest, widest] = std::minmax_element(
      m.strokes.begin(), m.strokes.end(),
      [](const StrokeMeasure& a, const StrokeMeasure& b) { return a.width_mm < b.width_mm; });
  if (widest->width_mm - narrowest->width_mm < kMinWidthGrowthMm)
    throw Error("fewer than two strokes grow wider with the descent: every stroke is " +
                fixed_text(narrowest->width_mm) + " to " + fixed_text(widest->width_mm) +
                " mm wide from " + fixed_text(m.strokes.front().descent_mm) + " to " +
                fixed_text(m.strokes.back().descent_mm) +
                " mm of descent (is the brush saturated from the touch on?)");
  c.monotone_table = collapse_plateaus(m.monotone);
  if (c.monotone_table.size() < 2) c.monotone_table.clear();
  return c;
}

std::vector<DescentSample> monotone_widths(std::vector<DescentSample> s) {
  std::sort(s.begin(), s.end(),
            [](const auto& a, const auto& b) { return a.descent_mm < b.descent_mm; });
  std::vector<std::pair<double, int>> pools;  // mean width, count
  for (const DescentSample& d : s) {
    pools.emplace_back(d.width_mm, 1);
    while (pools.size() > 1 && pools[pools.size() - 2].first > pools.back().first) {
      const auto b = pools.back();
      pools.pop_back();
      auto& a = pools.back();
      a.first = (a.first * a.second + b.first * b.second) / (a.second + b.second);
      a.second += b.second;
    }
  }
  std::size_t k = 0;
  for (const auto& [w, n] : pools)
    for (int i = 0; i < n; ++i) s[k++].width_mm = w;
  return s;
}

namespace {

float sample(const cv::Mat& m, cv::Point2d p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x + 1 >= m.cols || y + 1 >= m.rows) return 1.0f;  // off the sheet: paper
  const double fx = p.x - x, fy = p.y - y;
  const float* r0 = m.ptr<float>(y);
  const float* r1 = m.ptr<float>(y + 1);
  return static_cast<float>((1 - fy) * ((1 - fx) * r0[x] + fx * r0[x + 1]) +
                            fy * ((1 - fx) * r1[x] + fx * r1[x + 1]));
}

// From `p` along `step` (a unit vector) to where the ink ends (the level crosses `thr`), in px.
double run_to_edge(const cv::Mat& m, cv::Point2d p, cv::Point2d step, float thr, double limit) {
  const double dt = 0.1;
  float prev = sample(m, p);
  for (double t = dt; t < limit; t += dt) {
    const float v = sample(m, p + step * t);
    if (v >= thr) return t - dt + dt * (thr - prev) / std::max(v - prev, 1e-6f);
    prev = v;
  }
  return limit;
}

std::string stroke_name(const SheetStroke& s, std::size_t i) {
  return "stroke " + std::to_string(i + 1) + " (descent " + fixed_text(s.descent_mm) + " mm)";
}

// The widest point of the stroke's skeleton by the distance transform (rectified pixels).
cv::Point2d widest_on_skeleton(const cv::Mat& ink, cv::Point2d a, cv::Point2d b, double ppm) {
  cv::Mat labels;
  cv::connectedComponents(ink, labels, 8, CV_32S);
  const cv::Point2d mid = 0.5 * (a + b);
  const int id = labels.at<int>(cv::Point(mid));
  const cv::Mat blob = labels == id;
  cv::Mat dist, coarse, skeleton;
  cv::distanceTransform(blob, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  // The skeleton at about 5 px/mm (thinning takes as many passes as the stroke is wide), its
  // points taken back to full resolution.
  const int k = std::max(1, static_cast<int>(ppm / 5.0));
  cv::resize(blob, coarse, cv::Size(blob.cols / k, blob.rows / k), 0, 0, cv::INTER_AREA);
  skeleton = thin_zhang_suen(coarse > 127);  // cv::ximgproc::thinning's pixels
  const cv::Point2d along = (b - a) / cv::norm(b - a);
  const double length = cv::norm(b - a);
  double best = -1.0;
  cv::Point2d widest = mid;
  for (int y = 0; y < skeleton.rows; ++y)
    for (int x = 0; x < skeleton.cols; ++x) {
      if (!skeleton.at<std::uint8_t>(y, x)) continue;
      const cv::Point full(std::min(x * k + k / 2, dist.cols - 1),
                           std::min(y * k + k / 2, dist.rows - 1));
      const cv::Point2d d = cv::Point2d(full) - a;
      const double t = d.dot(along), off = std::abs(d.cross(along));
      if (t < 0.2 * length || t > 0.8 * length || off > 2.0 * ppm) continue;
      if (dist.at<float>(full) > best) {
        best = dist.at<float>(full);
        widest = cv::Point2d(full);
      }
    }
  return widest;
}

// The ink on the middle of the stroke's centre line: there (or Error), and the level half way
// between it and the paper — where its edges are.
float edge_level(const cv::Mat& rect, cv::Point2d a, cv::Point2d b, const std::string& name,
                 float paper, const MeasureOptions& o) {
  std::vector<float> centre;
  for (double t = 0.2; t <= 0.8; t += 0.02) centre.push_back(sample(rect, a + (b - a) * t));
  const auto inked =
      std::count_if(centre.begin(), centre.end(), [&](float v) { return v < 0.7f * paper; });
  if (static_cast<double>(inked) < o.ink_share_expected * static_cast<double>(centre.size()))
    throw Error(name + " is not where the sheet's description puts it: a photo of another sheet?");
  std::nth_element(centre.begin(), centre.begin() + centre.size() / 2, centre.end());
  return 0.5f * (paper + centre[centre.size() / 2]);
}

StrokeMeasure measure_stroke(const cv::Mat& rect, const SheetStroke& st, const std::string& name,
                             float paper, double ppm, const MeasureOptions& o) {
  const cv::Point2d a(st.from_mm.x() * ppm, st.from_mm.y() * ppm),
      b(st.to_mm.x() * ppm, st.to_mm.y() * ppm);
  const cv::Point2d along = (b - a) / std::max(cv::norm(b - a), 1e-9), across(-along.y, along.x);
  const float thr = edge_level(rect, a, b, name, paper, o);
  // The stroke's neighbourhood, the widest point of its skeleton there.
  const double pad = 12.0 * ppm;
  cv::Rect box(cv::Point(static_cast<int>(std::min(a.x, b.x) - pad),
                         static_cast<int>(std::min(a.y, b.y) - pad)),
               cv::Point(static_cast<int>(std::max(a.x, b.x) + pad),
                         static_cast<int>(std::max(a.y, b.y) + pad)));
  box &= cv::Rect(0, 0, rect.cols, rect.rows);
  const cv::Point2d origin = box.tl();
  const cv::Point2d widest =
      origin + widest_on_skeleton(rect(box) < thr, a - origin, b - origin, ppm);
  // Its width there: the cross-sections within a millimetre, edges interpolated to the level.
  std::vector<double> widths;
  const double limit = 30.0 * ppm;
  for (double s = -ppm; s <= ppm; s += 0.25 * ppm) {
    const cv::Point2d p = widest + along * s;
    widths.push_back(run_to_edge(rect, p, across, thr, limit) +
                     run_to_edge(rect, p, -across, thr, limit));
  }
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  return {st.descent_mm, widths[widths.size() / 2] / ppm, widest / ppm};
}

std::string direction_name(const Eigen::Vector2d& d) {
  const Eigen::Vector2d e = d.normalized();
  if (e.x() > 0.99) return "+u";
  if (e.x() < -0.99) return "-u";
  if (e.y() > 0.99) return "+v";
  if (e.y() < -0.99) return "-v";
  return "other";
}

// A lag stroke: its width as a width stroke's, and from its middle along it to where its ink
// ends: ℓ = (length + w/2) − that end's distance from the set-down point.
LagMeasure measure_lag(const cv::Mat& rect, const SheetStroke& st, std::size_t index, float paper,
                       double ppm, const MeasureOptions& o) {
  const std::string name = "lag stroke " + std::to_string(index + 1) + " (descent " +
                           fixed_text(st.descent_mm) + " mm, " +
                           direction_name(st.to_mm - st.from_mm) + ")";
  const StrokeMeasure w = measure_stroke(rect, st, name, paper, ppm, o);
  const cv::Point2d a(st.from_mm.x() * ppm, st.from_mm.y() * ppm),
      b(st.to_mm.x() * ppm, st.to_mm.y() * ppm);
  const double length = cv::norm(b - a);
  const cv::Point2d along = (b - a) / length;
  const float thr = edge_level(rect, a, b, name, paper, o);
  const double end = 0.5 * length + run_to_edge(rect, 0.5 * (a + b), along, thr, 1.5 * length);
  return {st.descent_mm, w.width_mm, (length - end) / ppm + 0.5 * w.width_mm,
          direction_name(st.to_mm - st.from_mm)};
}

// The curve's ink centre per column: (u, v) in mm, where a column has ink near the command.
std::vector<Eigen::Vector2d> curve_centreline(const cv::Mat& rect, const CalibrationSheet& sheet,
                                              float paper, double ppm) {
  std::vector<Eigen::Vector2d> out;
  const double u0 = sheet.curve_mm.front().x() + 12.0, u1 = sheet.curve_mm.back().x() - 4.0;
  for (const Eigen::Vector2d& q : sheet.curve_mm) {
    if (q.x() < u0 || q.x() > u1) continue;
    const double x = q.x() * ppm;
    double best = paper, at = 0.0;
    for (double v = q.y() - 4.0; v <= q.y() + 4.0; v += 0.05) {
      const float level = sample(rect, {x, v * ppm});
      if (level < best) {
        best = level;
        at = v;
      }
    }
    if (best > 0.7f * paper) continue;  // no ink here
    const float thr = 0.5f * (paper + static_cast<float>(best));
    const cv::Point2d p(x, at * ppm);
    const double down = run_to_edge(rect, p, {0, 1}, thr, 8.0 * ppm),
                 up = run_to_edge(rect, p, {0, -1}, thr, 8.0 * ppm);
    out.emplace_back(q.x(), at + 0.5 * (down - up) / ppm);
  }
  return out;
}

// The RMS distance in v between the measured centreline and a contact path (its v at each u).
double centreline_rms(const std::vector<Eigen::Vector2d>& measured,
                      const std::vector<Eigen::Vector2d>& contact) {
  double ss = 0.0;
  std::size_t k = 1;
  for (const Eigen::Vector2d& m : measured) {
    while (k + 1 < contact.size() && contact[k].x() < m.x()) ++k;
    const Eigen::Vector2d &a = contact[k - 1], &b = contact[k];
    const double t = b.x() > a.x() ? std::clamp((m.x() - a.x()) / (b.x() - a.x()), 0.0, 1.0) : 0.0;
    const double v = a.y() + t * (b.y() - a.y());
    ss += (m.y() - v) * (m.y() - v);
  }
  return std::sqrt(ss / static_cast<double>(measured.size()));
}

// relax_ratio (and the curve's own trail) from the turning-point curve; see the header.
void fit_relax(const cv::Mat& rect, const CalibrationSheet& sheet, float paper, double ppm,
               LagFit& fit) {
  const std::vector<Eigen::Vector2d> measured = curve_centreline(rect, sheet, paper, ppm);
  fit.curve_columns = static_cast<int>(measured.size());
  const double line = fit.lag_mm + fit.lag_per_mm * sheet.curve_descent_mm;
  if (measured.size() < 20 || !(line > 0.05)) return;
  const std::vector<double> descent(sheet.curve_mm.size(), sheet.curve_descent_mm);
  double best = 1e300;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 32; ++j) {
      BrushLag lag;
      lag.lag_mm = line * (0.5 + 0.025 * i);
      lag.relax_ratio = 0.25 * std::pow(2.0, j / 8.0);
      const double rms = centreline_rms(measured, contact_path(sheet.curve_mm, descent, lag));
      if (rms < best) {
        best = rms;
        fit.curve_lag_mm = lag.lag_mm;
        fit.relax_ratio = lag.relax_ratio;
      }
    }
  fit.curve_rms_mm = best;
  fit.relax_measured = true;
}

void check_curve(const cv::Mat& rect, const CalibrationSheet& sheet, float paper, double ppm,
                 const MeasureOptions& o) {
  int inked = 0, n = 0;
  for (std::size_t i = 0; i < sheet.curve_mm.size(); i += 4, ++n) {
    const Eigen::Vector2d& p = sheet.curve_mm[i];
    inked += sample(rect, {p.x() * ppm, p.y() * ppm}) < 0.7f * paper ? 1 : 0;
  }
  if (n && inked < o.ink_share_expected * n)
    throw Error(
        "the test curve is not where the sheet's description puts it: a photo of "
        "another sheet?");
}

float median_level(const cv::Mat& m) {
  std::vector<float> v;
  for (int y = 0; y < m.rows; y += 5)
    for (int x = 0; x < m.cols; x += 5) v.push_back(m.at<float>(y, x));
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

SheetMeasurement measure_sheet(const cv::Mat& photo, const CalibrationSheet& sheet,
                               const MeasureOptions& o) {
  if (photo.empty()) throw Error("the photo is empty");
  const cv::Mat norm = normalised(photo);
  SheetMeasurement m;
  m.marks = find_marks(norm, sheet, o);
  std::vector<cv::Point2f> on_sheet, in_photo;
  for (std::size_t i = 0; i < 4; ++i) {
    on_sheet.emplace_back(static_cast<float>(sheet.marks[i].centre_mm.x()),
                          static_cast<float>(sheet.marks[i].centre_mm.y()));
    in_photo.emplace_back(m.marks[i].photo_px);
  }
  m.sheet_to_photo = cv::Matx33d(cv::getPerspectiveTransform(on_sheet, in_photo));
  m.tilt_deg = homography_tilt_deg(m.sheet_to_photo, {0.5 * photo.cols, 0.5 * photo.rows});
  if (m.tilt_deg > o.max_tilt_deg)
    throw Error("the photo sees the sheet " + fixed_text(m.tilt_deg) +
                "° off straight above (the " +
                joined({m.marks[0].name, m.marks[1].name, m.marks[2].name, m.marks[3].name}) +
                " marks give that perspective; at most " + fixed_text(o.max_tilt_deg) +
                "°): take it from above");
  const double ppm = o.px_per_mm;
  const cv::Matx33d to_px(ppm, 0, 0, 0, ppm, 0, 0, 0, 1);
  cv::Mat rect;
  cv::warpPerspective(norm, rect, cv::Mat(m.sheet_to_photo * to_px.inv()),
                      cv::Size(static_cast<int>(std::lround(sheet.width_mm * ppm)),
                               static_cast<int>(std::lround(sheet.height_mm * ppm))),
                      cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 1.0);
  const float paper = median_level(rect);
  std::vector<DescentSample> samples;
  for (std::size_t i = 0; i < sheet.strokes.size(); ++i) {
    m.strokes.push_back(
        measure_stroke(rect, sheet.strokes[i], stroke_name(sheet.strokes[i], i), paper, ppm, o));
    samples.push_back({m.strokes.back().descent_mm, m.strokes.back().width_mm});
  }
  for (std::size_t i = 0; i < sheet.lag_strokes.size(); ++i)
    m.lags.push_back(measure_lag(rect, sheet.lag_strokes[i], i, paper, ppm, o));
  check_curve(rect, sheet, paper, ppm, o);
  if (!samples.empty()) {
    m.fit = fit_descent(samples);
    for (const DescentSample& s : samples)
      m.residuals_mm.push_back(s.descent_mm - m.fit.descent_for(s.width_mm));
    m.monotone = monotone_widths(samples);
  }
  if (!m.lags.empty()) {
    m.lag = fit_lag(m.lags);
    fit_relax(rect, sheet, paper, ppm, m.lag);
  }
  rect.convertTo(m.rectified, CV_8U, 230.0 / std::max(paper, 1e-3f));
  return m;
}

}  // namespace suiboku
