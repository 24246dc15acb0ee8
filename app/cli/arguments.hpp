// A small, strict command-line parser for suiboku-cli: known flags only, every value checked,
// errors that name the flag. Usage errors exit with status 2.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace suiboku::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Flag {
  std::string name;  // "--azimuth", "-o"
  bool takes_value;
};

class Arguments {
 public:
  // Parses argv[first..argc) against `flags`; throws UsageError on unknown or repeated flags or a
  // missing value.
  Arguments(int argc, char** argv, int first, const std::vector<Flag>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::optional<std::string> value(const std::string& flag) const;
  std::string required(const std::string& flag) const;
  // A finite number in [lo, hi]; nullopt when the flag is absent.
  std::optional<double> number(const std::string& flag, double lo, double hi) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

// Parses "W" or "WxH" (each in [16, 16384]).
std::pair<int, int> parse_size(const std::string& text, const std::string& flag);

}  // namespace suiboku::cli
