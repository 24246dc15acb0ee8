// Byte transport to a Dobot: a serial port through libserialport at 115200 8N1 (a real arm on its
// CP210x / CH340 USB bridge), or a tty opened with termios (the simulator's pseudo-terminal, which
// libserialport does not list). Port discovery flags the Magician's bridges.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace suiboku::dobot {

class Link {
 public:
  virtual ~Link() = default;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // What has arrived, waiting at most `timeout_ms` for the first byte.
  virtual std::vector<std::uint8_t> read(int timeout_ms) = 0;
  // The port's path, for messages.
  virtual std::string name() const { return "the port"; }
};

// /dev/pts/* and other ttys libserialport does not know open with termios; the rest with
// libserialport. Throws Error naming the path.
std::unique_ptr<Link> open_link(const std::string& path);

struct PortInfo {
  std::string name, description;
  int vid = 0, pid = 0;
  bool likely_magician = false;  // CP210x (VID 0x10C4) or CH340 (VID 0x1A86)
};
std::vector<PortInfo> list_ports();

}  // namespace suiboku::dobot
