#include "dobot/pty.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "dobot/transport.hpp"

using namespace suiboku::dobot;

TEST(PseudoTerminal, CarriesBytesRawBothWaysAndOutlivesItsClients) {
  PseudoTerminal pty;
  ASSERT_TRUE(std::filesystem::exists(pty.slave_path()));
  EXPECT_TRUE(pty.read(0).empty());  // nothing yet, and no waiting
  // Every byte value goes through unchanged (raw mode: no echo, no CR/LF translation, no ^C).
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  for (int client = 0; client < 2; ++client) {  // a second client opens the same path
    auto link = open_link(pty.slave_path());
    link->write(all);
    std::vector<std::uint8_t> got;
    for (int k = 0; k < 50 && got.size() < all.size(); ++k) {
      const auto b = pty.read(100);
      got.insert(got.end(), b.begin(), b.end());
    }
    EXPECT_EQ(got, all);
    pty.write(all);
    got.clear();
    for (int k = 0; k < 50 && got.size() < all.size(); ++k) {
      const auto b = link->read(100);
      got.insert(got.end(), b.begin(), b.end());
    }
    EXPECT_EQ(got, all);
    EXPECT_TRUE(link->read(20).empty());  // nothing echoed back
  }
}
