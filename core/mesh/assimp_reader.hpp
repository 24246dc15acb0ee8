// The mesh reader that runs inside the loader's isolated child (core/mesh/mesh_io.hpp): assimp
// with its data-structure validation and triangulation, the scene graph flattened with each
// node's transform, packed as bytes for the pipe (two uint64 counts, then V as float x y z per
// vertex, then F as int32 ids, three per triangle); and the caller's unpacking of that reply.
//
// It is its own module so the in-process fuzz target (tests/core/mesh/fuzz_mesh_reader.cpp) can
// run assimp at thousands of files a second; the product only ever calls it through
// run_isolated(), because assimp's readers can crash or hang on hostile files.
#pragma once

#include <string>

#include "core/mesh/mesh.hpp"

namespace suiboku {

// Throws Error naming `name` when assimp cannot read it.
std::string read_mesh_with_assimp(const std::string& name);

// The reply's arrays, checked for consistent counts (Error naming `name` otherwise). Ids and
// coordinates are checked later by build_mesh().
void decode_mesh_reply(const std::string& bytes, const std::string& name, RowMatrixX3f& V,
                       RowMatrixX3i& F);

}  // namespace suiboku
