// suiboku-cli: the headless face of Suiboku.
#include <exception>
#include <iostream>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/cli/command_specs.hpp"
#include "core/base/error.hpp"
#include "core/base/huge_page_allocator.hpp"

namespace {

using suiboku::cli::UsageError;

// The command named by argv[1] (and argv[2] for calibrate and experiment); a UsageError naming
// what is missing or unknown otherwise.
const suiboku::cli::CommandSpec& command_named(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "", second = argc > 2 ? argv[2] : "";
  if (const auto* c = suiboku::cli::find_command(first, second)) return *c;
  if (first == "calibrate")
    throw UsageError(second.empty() ? "calibrate needs sheet, measure or probe"
                                    : "calibrate: unknown step '" + second + "'");
  if (first == "experiment") throw UsageError("experiment needs turning-points or deviation");
  throw UsageError(first.empty() ? "no command given" : "unknown command '" + first + "'");
}

// `COMMAND --help` (or -h) anywhere after the command's name.
bool asks_for_help(int argc, char** argv, const suiboku::cli::CommandSpec& c) {
  for (int i = c.first_argument(); i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  suiboku::use_huge_pages_for_large_mats();
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if (command == "-h" || command == "--help" || command == "help") {
      std::cout << suiboku::cli::usage();
      return 0;
    }
    if (command == "--help-all") {  // every command's help: the man page's text (help2man)
      std::cout << suiboku::cli::help_all();
      return 0;
    }
    if (command == "--version") {
      std::cout << "suiboku-cli " SUIBOKU_VERSION "\n";
      return 0;
    }
    const std::string second = argc > 2 ? argv[2] : "";
    if (second == "--help" || second == "-h") {  // calibrate --help: its steps
      const std::string steps = suiboku::cli::group_help(command);
      if (!steps.empty()) {
        std::cout << steps;
        return 0;
      }
    }
    const suiboku::cli::CommandSpec& c = command_named(argc, argv);
    if (asks_for_help(argc, argv, c)) {
      std::cout << suiboku::cli::command_help(c);
      return 0;
    }
    return c.run(suiboku::cli::Arguments(argc, argv, c));
  } catch (const suiboku::cli::UsageError& e) {
    std::cerr << "suiboku-cli: " << (command.empty() ? "" : command + ": ") << e.what() << '\n'
              << suiboku::cli::usage();
    return 2;
  } catch (const suiboku::Error& e) {
    std::cerr << "suiboku-cli: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "suiboku-cli: internal error: " << e.what() << '\n';
    return 1;
  }
}
