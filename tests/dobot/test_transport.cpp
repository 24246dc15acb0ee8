#include "dobot/transport.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "dobot/pty.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

TEST(Transport, APortThatCannotOpenIsAnErrorNamingIt) {
  test::TempDir dir;
  const std::string missing = dir.file("ttyUSB9").string();
  try {
    open_link(missing);
    FAIL() << "opened a port that does not exist";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find(missing + ": cannot open"), 0u) << e.what();
  }
  // A file that is no terminal.
  const std::string file = dir.write("plain.txt", "hello").string();
  try {
    open_link(file);
    FAIL() << "opened a plain file as a port";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find(file + ": "), 0u) << e.what();
  }
}

TEST(Transport, ATtyLinkNamesItsPortAndReportsAHangUp) {
  auto pty = std::make_unique<PseudoTerminal>();
  const std::string path = pty->slave_path();
  auto link = open_link(path);
  EXPECT_EQ(link->name(), path);
  EXPECT_TRUE(link->read(10).empty());  // a read times out quietly
  pty.reset();                          // the device side goes away (a pulled cable)
  try {
    for (int k = 0; k < 10; ++k) link->read(50);
    FAIL() << "no hang-up seen";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": the port went away");
  }
}

TEST(Transport, PortListFlagsOnlyTheMagiciansBridges) {
  for (const PortInfo& p : list_ports())
    EXPECT_EQ(p.likely_magician, p.vid == 0x10C4 || p.vid == 0x1A86) << p.name;
}
