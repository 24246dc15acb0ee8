// Procedural test meshes with known geometry.
#pragma once

#include "core/mesh/mesh.hpp"

namespace suiboku::test {

// Icosahedron subdivided `levels` times, projected onto a sphere of `radius` at the origin.
Mesh make_icosphere(int levels, float radius);
// Torus around the y axis: ring radius R, tube radius r, nu × nv quads split in two.
Mesh make_torus(float R, float r, int nu, int nv);
// Axis-aligned cube [-h, h]³ with each face split into n×n quads (two triangles each).
Mesh make_cube(float h, int n = 1);
// Open cylinder around the y axis, radius r, height h (y in [-h/2, h/2]).
Mesh make_cylinder(float r, float h, int around, int along);

}  // namespace suiboku::test
