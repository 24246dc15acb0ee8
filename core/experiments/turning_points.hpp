// The paper's stroke experiment (§VIII, Fig. 15, Tables II–IV): a curve with six turning points
// whose angles of contingence are 135°, 93°, 130°, 81°, 148° and 150° (the angle between the
// curve's incoming and outgoing straight segments at the point: 180° is straight on), and how
// those angles come out on a painted stroke's centre line.
//
//   turning_point_curve  the curve as a polyline of 8 vertices in millimetres: a start, the six
//                        turning points, an end, segment_mm apart; each turn to the side that
//                        keeps its heading nearest the x axis (so it zigzags across the sheet;
//                        left first), centred on the origin
//   measured_angles_deg  at each turning point, the angle between the chords from the centre
//                        line's nearest point to the points arm_mm before and after it along the
//                        centre line (Bribiesca 2013's slope change between contiguous straight
//                        segments, with segments arm_mm long); NaN where the centre line does not
//                        come within arm_mm of the point
//   extract_drawn_curve  a polyline (millimetres) as the product extracts it from a line drawing
//                        (the paper's strokes "before B-spline fitting", §VI.A: "not smooth or
//                        unevenly sampled"): drawn with cv::polylines width_px whole pixels wide,
//                        not antialiased (the vectorizer reads the simplifier's binary output),
//                        at px_per_mm into an image just large enough, vectorized with the
//                        product's defaults (core/vectorize/vectorize.hpp: thinning, chain
//                        tracing, He–Yung split), and the pieces the split cut at the sharp turns
//                        joined end to end in order (they share their corner pixels), running
//                        from the polyline's first vertex as it does; one point per skeleton
//                        pixel. Throws Error when the drawing does not come back as one line.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/polyline2d.hpp"

namespace suiboku {

inline const std::vector<double> kTurningAnglesDeg{135, 93, 130, 81, 148, 150};

std::vector<Eigen::Vector2d> turning_point_curve(double segment_mm = 14.0);

std::vector<double> measured_angles_deg(const std::vector<Eigen::Vector2d>& centre_line,
                                        const std::vector<Eigen::Vector2d>& turning_points,
                                        double arm_mm);

struct DrawnCurve {
  Polyline2D px;  // the extracted polyline in the drawing's pixels (pixel centres at + 0.5)
  double px_per_mm = 1.0;
  Eigen::Vector2d origin_mm = Eigen::Vector2d::Zero();  // where the drawing's (0, 0) lies
  Eigen::Vector2d to_mm(const Eigen::Vector2d& p) const { return origin_mm + p / px_per_mm; }
  std::vector<Eigen::Vector2d> mm() const;
};

DrawnCurve extract_drawn_curve(const std::vector<Eigen::Vector2d>& polyline_mm, double px_per_mm,
                               int width_px = 3);

}  // namespace suiboku
