#include "core/io/file_hash.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

// FIPS 180-2's test vectors, published values (not computed by the code under test).
TEST(FileHash, MatchesThePublishedSha256Vectors) {
  EXPECT_EQ(sha256_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_bytes("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_bytes("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(FileHash, HashesAFilesBytesAndNamesAMissingOne) {
  const test::TempDir dir;
  const auto file = dir.write("abc.txt", "abc");
  EXPECT_EQ(sha256_file(file), sha256_bytes("abc"));
  const auto missing = dir.file("missing.ply");
  try {
    sha256_file(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
  }
}
