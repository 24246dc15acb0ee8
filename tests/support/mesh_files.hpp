// A Mesh written out as the text (or bytes) of a mesh file, for loader tests, fuzzer seeds and
// the mutation corpus; and the loader's refusals, as the loader tests check them.
#pragma once

#include <filesystem>
#include <string>

#include "core/mesh/mesh.hpp"

namespace suiboku::test {

// format: "off", "obj", "stl" (ASCII), "ply" (ASCII), "ply-binary" (little endian).
std::string mesh_file_text(const Mesh& mesh, const std::string& format);

// A plain OBJ grid big enough that reading it takes assimp well over a second, written to
// dir/slow.obj: for cancelling a load in flight.
std::filesystem::path write_slow_obj(const std::filesystem::path& dir);

// CPU seconds the mesh reader's child process uses to read `path` to the end (load_mesh): the
// yardstick against which a cancelled read shows that it was abandoned
// (tests/support/cpu_time.hpp).
double full_read_cpu_s(const std::filesystem::path& path);

// The message of the Error load_mesh throws for `path`; empty when the file loads.
std::string mesh_load_error(const std::filesystem::path& path);
// Expects load_mesh to refuse `path` with an Error that starts with the path and says `fault`.
void expect_mesh_refused(const std::filesystem::path& path, const std::string& fault);

}  // namespace suiboku::test
