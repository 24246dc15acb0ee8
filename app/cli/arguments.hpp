// A small, strict command-line parser for suiboku-cli, built from the command's declaration
// (app/cli/command_specs.hpp): known flags only, each at most once, every declared-required flag
// present, every value checked against its option's declaration (core/base/option_spec.hpp),
// errors that name the flag. Usage errors exit with status 2.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/command_specs.hpp"

namespace suiboku::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // Parses argv[command.first_argument()..argc) against the command's options; throws
  // UsageError on an unknown or repeated flag, a missing value, a value its option's declaration
  // refuses (a number out of range, a choice not offered) or a missing required flag.
  Arguments(int argc, char** argv, const CommandSpec& command);

  const CommandSpec& command() const { return *command_; }
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const OptionSpec& option) const { return has(std::string(option.flag)); }
  bool has(const std::string& flag) const;
  std::optional<std::string> value(const OptionSpec& option) const {
    return value(std::string(option.flag));
  }
  std::optional<std::string> value(const std::string& flag) const;
  std::string required(const OptionSpec& option) const;
  // A finite number within the option's range (a whole one for an Integer); nullopt when absent.
  std::optional<double> number(const OptionSpec& option) const;
  // One of a Choice option's values; nullopt when absent.
  std::optional<std::string> choice(const OptionSpec& option) const;

 private:
  const CommandSpec* command_;
  std::vector<CommandOption> options_;  // the command's own and its groups'
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  // A flag this command does not declare is the program's mistake, not the user's.
  void check_declared(const std::string& flag) const;
};

// Parses "W" or "WxH" (each in [16, 16384]).
std::pair<int, int> parse_size(const std::string& text, const std::string& flag);

}  // namespace suiboku::cli
