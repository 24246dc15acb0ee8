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

TEST(Error, NamingFileGivesAStepsErrorTheFileAndPassesItsResultOn) {
  EXPECT_EQ(naming_file("photo.jpg", [] { return 7; }), 7);
  try {
    naming_file("photo.jpg", []() -> int { throw Error("marks: 2 of 4 found"); });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "photo.jpg: marks: 2 of 4 found");
  }
  // Only core's Error is named: anything else is not the file's fault and goes on as it is.
  EXPECT_THROW(naming_file("photo.jpg", [] { throw std::bad_alloc(); }), std::bad_alloc);
}
