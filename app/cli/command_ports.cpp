// suiboku-cli ports
// Lists the serial ports libserialport sees and flags the likely Dobot Magicians (CP210x or CH340
// USB bridges).
#include <iomanip>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/commands.hpp"
#include "dobot/transport.hpp"

namespace suiboku::cli {

int run_ports(const Arguments& args) {
  if (!args.positional().empty()) throw UsageError("ports takes no arguments");
  const auto ports = dobot::list_ports();
  if (ports.empty()) std::cout << "no serial ports found\n";
  for (const auto& p : ports) {
    std::cout << p.name << "  " << p.description;
    if (p.vid)
      std::cout << "  (USB " << std::hex << std::setw(4) << std::setfill('0') << p.vid << ':'
                << std::setw(4) << p.pid << std::dec << std::setfill(' ') << ')';
    if (p.likely_magician) std::cout << "  <- likely a Dobot Magician";
    std::cout << '\n';
  }
  return 0;
}

}  // namespace suiboku::cli
