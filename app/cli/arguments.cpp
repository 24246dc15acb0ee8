#include "app/cli/arguments.hpp"

#include <charconv>
#include <cmath>

namespace suiboku::cli {

Arguments::Arguments(int argc, char** argv, int first, const std::vector<Flag>& flags) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-' &&
        !(arg.size() > 1 && (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.'))) {
      const Flag* flag = nullptr;
      for (const Flag& f : flags)
        if (f.name == arg) flag = &f;
      if (!flag) throw UsageError("unknown option " + arg);
      if (values_.count(arg)) throw UsageError(arg + " given twice");
      if (flag->takes_value) {
        if (i + 1 >= argc) throw UsageError(arg + " needs a value");
        values_[arg] = argv[++i];
      } else {
        values_[arg] = "";
      }
    } else {
      positional_.push_back(arg);
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Arguments::required(const std::string& flag) const {
  const auto v = value(flag);
  if (!v || v->empty()) throw UsageError(flag + " is required");
  return *v;
}

std::optional<double> Arguments::number(const std::string& flag, double lo, double hi) const {
  const auto v = value(flag);
  if (!v) return std::nullopt;
  double x = 0.0;
  const char* end = v->data() + v->size();
  const auto [ptr, ec] = std::from_chars(v->data(), end, x);
  if (ec != std::errc() || ptr != end || !std::isfinite(x))
    throw UsageError(flag + ": expected a number, got '" + *v + "'");
  if (x < lo || x > hi)
    throw UsageError(flag + ": " + *v + " is out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return x;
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
