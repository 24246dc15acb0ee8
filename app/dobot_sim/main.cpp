// dobot-sim [--link PATH] [--time-scale X] [--queue N] [--trace OUT.json] [--tool-x MM]
// The simulated Dobot Magician on a pseudo-terminal (dobot/sim_engine.hpp): prints the port's path,
// answers the Dobot protocol like the device, runs its queue in simulated time (--time-scale > 1
// runs faster than real time), and on exit (SIGINT / SIGTERM) writes a JSON trace of every
// executed command.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "dobot/pty.hpp"
#include "dobot/sim_engine.hpp"

namespace {

volatile std::sig_atomic_t stop = 0;
void on_signal(int) {
  stop = 1;
}

double number(const char* flag, const char* text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (!end || *end || !(v >= lo && v <= hi)) {
    std::cerr << "dobot-sim: " << flag << ": '" << text << "' must be a number in [" << lo << ", "
              << hi << "]\n";
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace suiboku;
  std::string link, trace_path;
  double time_scale = 1.0;
  dobot::SimOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::cerr << "dobot-sim: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--link")
      link = value();
    else if (a == "--trace")
      trace_path = value();
    else if (a == "--time-scale")
      time_scale = number("--time-scale", value(), 0.01, 10000.0);
    else if (a == "--queue")
      options.queue_capacity = static_cast<std::size_t>(number("--queue", value(), 1, 1024));
    else {
      std::cerr
          << "dobot-sim: unknown option " << a
          << "\nusage: dobot-sim [--link PATH] [--time-scale X] [--queue N] [--trace OUT.json]\n";
      return 2;
    }
  }
  try {
    dobot::PseudoTerminal pty;
    dobot::SimulatedDobot sim(options);
    if (!link.empty()) {
      std::error_code ec;
      std::filesystem::remove(link, ec);
      std::filesystem::create_symlink(pty.slave_path(), link, ec);
      if (ec) throw file_error(link, "cannot make the link: " + ec.message());
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::cout << (link.empty() ? pty.slave_path() : link) << std::endl;
    auto last = std::chrono::steady_clock::now();
    while (!stop) {
      const auto bytes = pty.read(2);
      const auto now = std::chrono::steady_clock::now();
      sim.advance(std::chrono::duration<double>(now - last).count() * time_scale);
      last = now;
      if (!bytes.empty()) {
        const auto reply = sim.receive(bytes);
        if (!reply.empty()) pty.write(reply);
      }
    }
    if (!trace_path.empty()) {
      nlohmann::json t = nlohmann::json::array();
      for (const auto& e : sim.trace())
        t.push_back({{"index", e.index},
                     {"id", e.id},
                     {"start_s", e.start_s},
                     {"end_s", e.end_s},
                     {"from", {e.from.x(), e.from.y(), e.from.z()}},
                     {"to", {e.to.x(), e.to.y(), e.to.z()}},
                     {"moved", e.moved},
                     {"alarm", e.alarm}});
      write_file_atomically(trace_path,
                            nlohmann::json{{"dobot_sim_trace", 1}, {"commands", t}}.dump(1) + "\n");
    }
    if (!link.empty()) std::filesystem::remove(link);
  } catch (const Error& e) {
    std::cerr << "dobot-sim: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
