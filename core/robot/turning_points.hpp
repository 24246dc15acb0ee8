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
#pragma once

#include <Eigen/Core>
#include <vector>

namespace suiboku {

inline const std::vector<double> kTurningAnglesDeg{135, 93, 130, 81, 148, 150};

std::vector<Eigen::Vector2d> turning_point_curve(double segment_mm = 14.0);

std::vector<double> measured_angles_deg(const std::vector<Eigen::Vector2d>& centre_line,
                                        const std::vector<Eigen::Vector2d>& turning_points,
                                        double arm_mm);

}  // namespace suiboku
