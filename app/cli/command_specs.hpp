// Every suiboku-cli command, declared once (vpype's click-declared commands): its name, operands,
// one line of what it does and the options it takes (core/base/option_spec.hpp), some of them
// required. The parser (app/cli/arguments.hpp), the usage, each command's `--help` and
// `--help-all` (which help2man turns into the man page) are all built from this table.
//
//   command_specs()        every command, in the order the usage lists them
//   find_command(a, b)     the command named by argv's first one or two words, or nullptr
//   usage()                the top-level usage: one synopsis a command, the exit statuses
//   command_help(c)        `suiboku-cli COMMAND --help`: synopsis, summary, each option
//   help_all()             usage() and every command's help (the man page's text)
//   group_help(g)          `suiboku-cli calibrate --help`: the synopses of g's subcommands and
//                          their summaries; empty when g names no group
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/option_spec.hpp"

namespace suiboku::cli {

class Arguments;

struct CommandOption {
  const OptionSpec* spec = nullptr;
  bool required = false;
  std::string_view value_name = {};  // this command's placeholder, when not the option's own
  std::string_view value() const { return value_name.empty() ? spec->value_name : value_name; }
};

// Options that several commands share, listed under their own heading ("camera options").
struct OptionGroup {
  std::string_view name;
  std::vector<CommandOption> options;
};

struct CommandSpec {
  std::string_view name;      // "paint", "calibrate sheet"
  std::string_view operands;  // "MESH"
  std::string_view summary;
  std::vector<CommandOption> options;
  std::vector<const OptionGroup*> groups;
  int (*run)(const Arguments& args) = nullptr;

  // The argv index of the first argument after the command's name.
  int first_argument() const;
  // Every option the command takes, its own and its groups'.
  std::vector<CommandOption> all_options() const;
};

const std::vector<CommandSpec>& command_specs();
const CommandSpec* find_command(std::string_view first, std::string_view second);
std::string usage();
std::string command_help(const CommandSpec& command);
std::string help_all();
std::string group_help(std::string_view group);

}  // namespace suiboku::cli
