// A pseudo-terminal for the simulated Dobot: the master side, raw (no echo, no line
// discipline), with the slave's path for clients to open as if it were /dev/ttyUSB0. POSIX only;
// errors are Error with the system's message.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace suiboku::dobot {

class PseudoTerminal {
 public:
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  // Bytes the client wrote, waiting at most `timeout_ms` for the first (0: do not wait).
  std::vector<std::uint8_t> read(int timeout_ms);
  void write(std::span<const std::uint8_t> bytes);

 private:
  int master_ = -1;
  int slave_keepalive_ = -1;  // held open so the master does not see hang-ups between clients
  std::string slave_path_;
};

}  // namespace suiboku::dobot
