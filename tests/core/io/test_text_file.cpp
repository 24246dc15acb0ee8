#include "core/io/text_file.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

TEST(TextFile, ReadsEveryByte) {
  const test::TempDir dir;
  const std::string text = std::string("line one\nline two\r\n") + '\0' + "after a NUL";
  EXPECT_EQ(read_text_file(dir.write("t.json", text)), text);
  EXPECT_EQ(read_text_file(dir.write("empty.json", "")), "");
}

TEST(TextFile, NamesAMissingFileAndADirectory) {
  const test::TempDir dir;
  for (const auto& path : {dir.file("missing.json"), dir.path()}) {
    try {
      read_text_file(path);
      FAIL() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
}
