#include "core/mesh/assimp_reader.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

// The reply format by hand: two uint64 counts, then the floats, then the ids.
std::string reply(std::uint64_t vertices, std::uint64_t faces, std::size_t payload) {
  const std::uint64_t counts[2] = {vertices, faces};
  std::string out(reinterpret_cast<const char*>(counts), sizeof counts);
  out.append(payload, '\0');
  return out;
}

}  // namespace

TEST(AssimpReader, ReadsAnOffAndItsReplyDecodesToTheFileGeometry) {
  const test::TempDir dir;
  // A quad with one vertex lifted, split by assimp's triangulation into two triangles.
  const auto file = dir.write("quad.off", "OFF\n4 1 0\n0 0 0\n2 0 0\n2 3 0\n0 3 4\n4 0 1 2 3\n");
  RowMatrixX3f V;
  RowMatrixX3i F;
  decode_mesh_reply(read_mesh_with_assimp(file.string()), file.string(), V, F);
  ASSERT_EQ(F.rows(), 2);
  ASSERT_GE(V.rows(), 4);
  // Every corner of the file appears among the vertices, every id is in range.
  const float corners[4][3] = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 4}};
  for (const auto& c : corners) {
    bool found = false;
    for (Eigen::Index v = 0; v < V.rows(); ++v)
      found |= V(v, 0) == c[0] && V(v, 1) == c[1] && V(v, 2) == c[2];
    EXPECT_TRUE(found) << c[0] << " " << c[1] << " " << c[2];
  }
  EXPECT_GE(F.minCoeff(), 0);
  EXPECT_LT(F.maxCoeff(), V.rows());
}

TEST(AssimpReader, AnUnreadableFileIsAnErrorNamingIt) {
  const test::TempDir dir;
  const auto file = dir.write("noise.off", "OFF\nthis is not a mesh at all\n");
  try {
    read_mesh_with_assimp(file.string());
    FAIL() << "read";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string(), 0), 0u) << e.what();
  }
}

TEST(AssimpReader, AShortOrInconsistentReplyIsRefused) {
  RowMatrixX3f V;
  RowMatrixX3i F;
  EXPECT_THROW(decode_mesh_reply("abc", "m.off", V, F), Error);
  EXPECT_THROW(decode_mesh_reply(reply(3, 1, 3 * 12), "m.off", V, F), Error);  // ids missing
  EXPECT_THROW(decode_mesh_reply(reply(std::uint64_t(1) << 40, 0, 0), "m.off", V, F), Error);
  decode_mesh_reply(reply(3, 1, 3 * 12 + 12), "m.off", V, F);
  EXPECT_EQ(V.rows(), 3);
  EXPECT_EQ(F.rows(), 1);
}
