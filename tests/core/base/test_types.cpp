#include "core/base/types.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

// The aliases are row-major so that a row — one point, one face — is contiguous: stages hand
// `V.row(i).data()` to code that reads three floats in a row.
TEST(Types, ARowIsOneContiguousPoint) {
  RowMatrixX3f v(2, 3);
  v << 1, 2, 3, 4, 5, 6;
  const float* p = v.data();
  for (int k = 0; k < 6; ++k) EXPECT_EQ(p[k], static_cast<float>(k + 1));
  EXPECT_EQ(v.row(1).data(), p + 3);
  RowMatrixX3i f(1, 3);
  f << 7, 8, 9;
  EXPECT_EQ(f.data()[2], 9);
  static_assert(RowMatrixX2f::IsRowMajor && RowMatrixX4f::IsRowMajor && RowMatrixX2i::IsRowMajor);
  static_assert(RowMatrixX4f::ColsAtCompileTime == 4);
}
