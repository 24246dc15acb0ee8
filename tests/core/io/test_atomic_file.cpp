#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

TEST(AtomicFile, WritesAndReplacesWithoutLeavingTemporaries) {
  test::TempDir dir;
  write_file_atomically(dir.file("a.txt"), "first");
  write_file_atomically(dir.file("a.txt"), "second");
  EXPECT_EQ(test::read_text(dir.file("a.txt")), "second");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) (void)e, ++files;
  EXPECT_EQ(files, 1);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
  test::TempDir dir;
  const auto target = dir.file("missing/sub/out.png");
  try {
    write_file_atomically(target, "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(target));
}

TEST(AtomicFile, WritesThroughSymlinksAndLeavesDevicesAlone) {
  test::TempDir dir;
  write_file_atomically(dir.file("real.txt"), "old");
  std::filesystem::create_symlink(dir.file("real.txt"), dir.file("link.txt"));
  write_file_atomically(dir.file("link.txt"), "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("link.txt")));
  EXPECT_EQ(test::read_text(dir.file("real.txt")), "new");

  // A pipe (like /dev/null, not a regular file) is written in place, not replaced.
  const auto fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);  // keeps a reader attached
  ASSERT_GE(reader, 0);
  write_file_atomically(fifo, "through the pipe");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  char buf[64] = {};
  EXPECT_EQ(::read(reader, buf, sizeof buf), 16);
  EXPECT_EQ(std::string(buf), "through the pipe");
  ::close(reader);
}

TEST(AtomicWriteBatch, WritesAllOrNone) {
  suiboku::test::TempDir dir;
  const auto a = dir.file("a.txt"), b = dir.file("b.txt");
  suiboku::write_file_atomically(a, "old a");
  {
    suiboku::AtomicWriteBatch batch;
    suiboku::write_file_atomically(a, "new a");
    suiboku::write_file_atomically(b, "new b");
    EXPECT_EQ(suiboku::test::read_text(a), "old a");  // staged, not yet in place
    EXPECT_FALSE(std::filesystem::exists(b));
  }  // destroyed uncommitted: an error part-way
  EXPECT_EQ(suiboku::test::read_text(a), "old a");
  EXPECT_FALSE(std::filesystem::exists(b));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);  // no temps
  {
    suiboku::AtomicWriteBatch batch;
    suiboku::write_file_atomically(a, "new a");
    suiboku::write_file_atomically(b, "new b");
    batch.commit();
  }
  EXPECT_EQ(suiboku::test::read_text(a), "new a");
  EXPECT_EQ(suiboku::test::read_text(b), "new b");
}

TEST(CheckOutputPaths, RefusesInputsByInodeMissingFoldersAndRepeats) {
  suiboku::test::TempDir dir;
  const auto in = dir.write("m.off", "mesh");
  std::filesystem::create_hard_link(in, dir.file("alias.off"));
  const auto error = [&](std::vector<std::filesystem::path> outputs) -> std::string {
    try {
      suiboku::check_output_paths({in}, outputs);
    } catch (const suiboku::Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error({in}).find("refusing to write: is the input file"), std::string::npos);
  EXPECT_NE(error({dir.file("alias.off")}).find("is the input file"), std::string::npos);
  EXPECT_NE(error({dir.path() / "." / "m.off"}).find("is the input file"), std::string::npos);
  EXPECT_NE(error({dir.file("no/x.svg")}).find("folder"), std::string::npos);
  EXPECT_NE(error({dir.file("o.png"), dir.file("o.png")}).find("another output"),
            std::string::npos);
  EXPECT_NE(error({dir.path()}).find("is a directory"), std::string::npos);
  EXPECT_EQ(error({dir.file("o.png"), dir.file("o.svg")}), "");
  EXPECT_EQ(suiboku::test::read_text(in), "mesh");
}
