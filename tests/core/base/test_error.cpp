#include "core/base/error.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(Error, NamesTheFileAndTheField) {
  EXPECT_STREQ(file_error("a.suiboku", "not JSON").what(), "a.suiboku: not JSON");
  EXPECT_STREQ(field_error("a.suiboku", "strokes[2].t_min", "missing").what(),
               "a.suiboku: strokes[2].t_min: missing");
}

TEST(Error, IsTheOneStandardExceptionEveryFaceCatches) {
  try {
    throw field_error("c.json", "paper.x_min", "must be a number");
  } catch (const std::exception& e) {  // what the CLI's main and the GUI's guarded() catch
    EXPECT_NE(dynamic_cast<const Error*>(&e), nullptr);
    EXPECT_STREQ(e.what(), "c.json: paper.x_min: must be a number");
  }
}
