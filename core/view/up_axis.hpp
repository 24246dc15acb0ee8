// The model's up axis: which world axis points up in the painting (issue "strokes a painter
// would draw", item 5). Mesh formats rarely say (PLY, OFF, OBJ and STL carry no up axis; scanned
// and graphics models are mostly stored y-up, CAD and 3D-printing models z-up), so when the user
// does not choose, guess_up_axis decides between +y and +z by how the model would stand:
//
//   support(u) = area of the convex hull, in the plane across u, of the vertices within
//                base_fraction of the model's extent along u above its lowest vertex,
//                divided by the area of the model's bounding box in that plane
//   up = +z when support(+z) > z_preference · support(+y), else +y
//
// A standing figure or an animal on its feet has its base (soles, hooves, a flat bottom) wide
// apart along the floor, while the side it would lie on is one rounded patch: the axis whose
// lowest slice spreads widest is up. The margin keeps y-up, the common case, unless z is clearly
// better.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/mesh/mesh.hpp"

namespace suiboku {

enum class UpAxis : std::uint8_t { PosX, NegX, PosY, NegY, PosZ, NegZ };

std::string_view up_axis_name(UpAxis up);  // "x", "-x", "y", "-y", "z", "-z"
std::optional<UpAxis> parse_up_axis(std::string_view name);
Eigen::Vector3d up_vector(UpAxis up);
// The direction the eye looks from at azimuth 0, elevation 0 (the model's front): +z for y-up
// models, −y for z-up ones (the usual "front" of z-up tools), each at a right angle to up.
Eigen::Vector3d front_vector(UpAxis up);

struct UpAxisGuessOptions {
  float base_fraction = 0.03f;
  float z_preference = 1.5f;
};

// support(u) above, in [0, 1].
float base_support(const RowMatrixX3f& V, UpAxis up, float base_fraction);

UpAxis guess_up_axis(const Mesh& mesh, const UpAxisGuessOptions& options = {});

}  // namespace suiboku
