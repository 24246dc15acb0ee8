// Hostile mesh files: each is refused by load_mesh with an Error naming the file and
// what is wrong, quickly, without a crash or a hang.
#include "core/mesh/mesh_file_checks.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdint>
#include <thread>

#include "core/base/error.hpp"
#include "core/mesh/mesh_io.hpp"
#include "tests/support/cpu_time.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/shapes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using suiboku::test::TempDir;

namespace {

const Mesh& sphere() {
  static const Mesh m = test::make_icosphere(1, 1.0f);
  return m;
}

// Refused, and cheaply: a hostile file must not make the reader spin. Counted in CPU seconds
// (the reader's child and this process), which a busy machine does not stretch.
void expect_refused(const std::filesystem::path& path, const std::string& fault) {
  const double before = test::reaped_children_cpu_s() + test::own_cpu_s();
  test::expect_mesh_refused(path, fault);
  EXPECT_LT(test::reaped_children_cpu_s() + test::own_cpu_s() - before, 5.0) << path;
}

}  // namespace

TEST(MeshFileChecks, EveryWrittenFormatLoads) {
  TempDir dir;
  for (const char* format : {"off", "obj", "stl", "ply", "ply-binary"}) {
    const std::string ext = std::string(format) == "ply-binary" ? "ply" : format;
    const Mesh m = load_mesh(
        dir.write(std::string("s_") + format + "." + ext, test::mesh_file_text(sphere(), format)));
    EXPECT_EQ(m.num_faces(), sphere().num_faces()) << format;
  }
}

TEST(MeshFileChecks, FifoIsRefusedWithoutBlocking) {
  TempDir dir;
  const auto fifo = dir.file("pipe.ply");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(fifo, "FIFO");  // opening it for reading would block for ever
}

TEST(MeshFileChecks, TruncatedFilesAreNamed) {
  TempDir dir;
  const std::string off = test::mesh_file_text(sphere(), "off");
  expect_refused(dir.write("cut.off", off.substr(0, off.rfind('\n', off.size() / 2) + 1)),
                 "ends after");
  const std::string ply = test::mesh_file_text(sphere(), "ply-binary");
  expect_refused(dir.write("cut.ply", ply.substr(0, ply.size() / 2)), "truncated");
  const std::string ascii = test::mesh_file_text(sphere(), "ply");
  expect_refused(dir.write("cut_ascii.ply", ascii.substr(0, ascii.find("end_header") + 11 + 30)),
                 "truncated");
}

TEST(MeshFileChecks, CountsBeyondTheFileSizeAreRefusedBeforeReading) {
  TempDir dir;
  expect_refused(dir.write("huge.off", "OFF\n10000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                 "10000000 vertices");
  expect_refused(dir.write("huge.ply",
                           "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                           "property float x\nend_header\n"),
                 "4000000000 vertex");
  std::string stl(84, '\0');
  const std::uint32_t n = 1000000;
  stl.replace(80, 4, reinterpret_cast<const char*>(&n), 4);
  expect_refused(dir.write("huge.stl", stl), "1000000 triangles");
}

TEST(MeshFileChecks, PlyHeaderWithoutEndIsRefused) {
  TempDir dir;
  // The 40-byte header that made the reader spin for ever.
  expect_refused(dir.write("spin.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "end_header");
  expect_refused(dir.write("keyword.ply", "ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n"),
                 "header line 3");
}

TEST(MeshFileChecks, OffFaceIdsOutOfRangeAreNamed) {
  TempDir dir;
  expect_refused(dir.write("beyond.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                 "face 0 refers to vertex 3, outside [0, 3)");
  expect_refused(dir.write("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
                 "refers to vertex -1");
  expect_refused(dir.write("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "at least 3");
}

TEST(MeshFileChecks, PlyFaceIdsOutOfRangeAreRefused) {
  TempDir dir;
  std::string ply = test::mesh_file_text(sphere(), "ply");
  const std::size_t last = ply.rfind("\n3 ", ply.size() - 2);
  ply = ply.substr(0, last) + "\n3 0 1 99999\n";
  const std::string msg = test::mesh_load_error(dir.write("beyond.ply", ply));
  EXPECT_NE(msg.find("beyond.ply"), std::string::npos) << msg;
  EXPECT_NE(msg.find("range"), std::string::npos) << msg;
}

TEST(MeshFileChecks, HugeCoordinatesAreRefused) {
  TempDir dir;
  expect_refused(dir.write("far.off", "OFF\n3 1 0\n0 0 0\n1e38 0 0\n0 1 0\n3 0 1 2\n"),
                 "vertex 1 has a coordinate beyond");
  expect_refused(dir.write("far.obj", "v 0 0 0\nv 1 0 0\nv 0 3e9 0\nf 1 2 3\n"), "beyond");
}

TEST(MeshFileChecks, CancelStopsTheReader) {
  TempDir dir;
  const auto path = dir.write("s.ply", test::mesh_file_text(sphere(), "ply"));
  MeshLoadOptions options;
  options.cancelled = [] { return true; };
  EXPECT_THROW(load_mesh(path, nullptr, options), Cancelled);
}

TEST(MeshFileChecks, BytesCheckAcceptsWhatItShould) {
  // The in-memory entry (the fuzzer's) agrees with the file entry on a good file.
  EXPECT_NO_THROW(check_mesh_bytes(test::mesh_file_text(sphere(), "off"), ".off", "s.off"));
  EXPECT_NO_THROW(check_mesh_bytes(test::mesh_file_text(sphere(), "ply-binary"), ".PLY", "s"));
  EXPECT_THROW(check_mesh_bytes("OFF\n1 0 0\n0 0\n", ".off", "s.off"), Error);
}
