#include "app/cli/arguments.hpp"

#include <charconv>
#include <cmath>

namespace suiboku::cli {

Arguments::Arguments(int argc, char** argv, const CommandSpec& command)
    : command_(&command), options_(command.all_options()) {
  for (int i = command.first_argument(); i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-' &&
        !(arg.size() > 1 && (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.'))) {
      const OptionSpec* option = nullptr;
      for (const CommandOption& o : options_)
        if (o.spec->flag == arg) option = o.spec;
      if (!option) throw UsageError("unknown option " + arg);
      if (values_.count(arg)) throw UsageError(arg + " given twice");
      if (option->takes_value()) {
        if (i + 1 >= argc) throw UsageError(arg + " needs a value");
        values_[arg] = argv[++i];
        // Every value meets its declaration before the command runs (and reads no file).
        if (option->numeric()) number(*option);
        if (option->kind == OptionKind::Choice) choice(*option);
      } else {
        values_[arg] = "";
      }
    } else {
      positional_.push_back(arg);
    }
  }
  for (const CommandOption& o : options_)
    if (o.required) required(*o.spec);
}

void Arguments::check_declared(const std::string& flag) const {
  for (const CommandOption& o : options_)
    if (o.spec->flag == flag) return;
  throw std::logic_error("suiboku-cli " + std::string(command_->name) + " reads " + flag +
                         ", which it does not declare");
}

bool Arguments::has(const std::string& flag) const {
  check_declared(flag);
  return values_.count(flag) > 0;
}

std::optional<std::string> Arguments::value(const std::string& flag) const {
  check_declared(flag);
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Arguments::required(const OptionSpec& option) const {
  const auto v = value(option);
  if (!v || v->empty()) throw UsageError(std::string(option.flag) + " is required");
  return *v;
}

std::optional<double> Arguments::number(const OptionSpec& option) const {
  const std::string flag(option.flag);
  const auto v = value(option);
  if (!v) return std::nullopt;
  double x = 0.0;
  const char* end = v->data() + v->size();
  const auto [ptr, ec] = std::from_chars(v->data(), end, x);
  if (ec != std::errc() || ptr != end || !std::isfinite(x))
    throw UsageError(flag + ": expected a number, got '" + *v + "'");
  if (option.kind == OptionKind::Integer && x != std::floor(x))
    throw UsageError(flag + ": expected a whole number, got '" + *v + "'");
  if (!option.range.contains(x))
    throw UsageError(flag + ": " + *v + " is out of range " + range_text(option.range));
  return x;
}

std::optional<std::string> Arguments::choice(const OptionSpec& option) const {
  const auto v = value(option);
  if (!v || offers_choice(option, *v)) return v;
  throw UsageError(std::string(option.flag) + ": '" + *v + "' is not one of " +
                   choice_list(option));
}

std::pair<int, int> parse_size(const std::string& text, const std::string& flag) {
  const auto parse_int = [&](std::string_view s) {
    int x = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
      throw UsageError(flag + ": expected W or WxH in pixels, got '" + text + "'");
    if (x < 16 || x > 16384)
      throw UsageError(flag + ": " + std::to_string(x) + " is out of range [16, 16384]");
    return x;
  };
  const auto x = text.find('x');
  if (x == std::string::npos) {
    const int w = parse_int(text);
    return {w, w};
  }
  return {parse_int(std::string_view(text).substr(0, x)),
          parse_int(std::string_view(text).substr(x + 1))};
}

}  // namespace suiboku::cli
