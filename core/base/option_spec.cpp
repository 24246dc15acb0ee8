#include "core/base/option_spec.hpp"

#include <sstream>

namespace suiboku {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

std::string choice_list(const OptionSpec& spec) {
  std::string out;
  for (const char c : spec.choices) out += c == '|' ? std::string(", ") : std::string(1, c);
  return out;
}

bool offers_choice(const OptionSpec& spec, std::string_view value) {
  std::string_view rest = spec.choices;
  for (;;) {
    const auto bar = rest.find('|');
    if (rest.substr(0, bar) == value) return true;
    if (bar == std::string_view::npos) return false;
    rest.remove_prefix(bar + 1);
  }
}

std::string range_text(const OptionRange& range) {
  return std::string("[")
      .append(number_text(range.min))
      .append(", ")
      .append(number_text(range.max))
      .append("]");
}

std::string describe_values(const OptionSpec& spec) {
  switch (spec.kind) {
    case OptionKind::Real:
      return std::string("a number in ").append(range_text(spec.range));
    case OptionKind::Integer:
      return std::string("a whole number in ").append(range_text(spec.range));
    case OptionKind::Choice:
      return std::string("one of ").append(choice_list(spec));
    case OptionKind::Switch:
      return "no value";
    case OptionKind::Text:
      return "a text";
    case OptionKind::Path:
      return "a file path";
  }
  return {};
}

std::string describe_default(const OptionSpec& spec) {
  if (!spec.default_text.empty() || !spec.numeric()) return std::string(spec.default_text);
  return number_text(spec.range.default_value);
}

std::string option_synopsis(const OptionSpec& spec, std::string_view value_name, bool required) {
  std::string s(spec.flag);
  if (spec.takes_value()) s.append(" ").append(value_name.empty() ? spec.value_name : value_name);
  return required ? s : std::string("[").append(s).append("]");
}

std::string wrap_words(const std::vector<std::string>& words, std::size_t indent,
                       std::size_t width) {
  std::string out, line;
  for (const std::string& w : words) {
    if (line.size() > indent && line.size() + 1 + w.size() > width) {
      out.append(line).append("\n");
      line = std::string(indent, ' ').append(w);
    } else {
      line.append(line.empty() ? "" : " ").append(w);
    }
  }
  return out.append(line).append("\n");
}

std::string option_help_line(const OptionSpec& spec, std::string_view value_name, bool required) {
  constexpr std::size_t kColumn = 24;
  std::string head = std::string("  ").append(spec.flag);
  if (spec.takes_value())
    head.append(" ").append(value_name.empty() ? spec.value_name : value_name);
  std::string text(spec.help);
  const bool numbers = spec.kind == OptionKind::Text && spec.range.max > spec.range.min;
  if (spec.numeric() || spec.kind == OptionKind::Choice)
    text.append("; ").append(describe_values(spec));
  if (numbers) {  // a list of numbers ("MIN:MAX"), each held to the range
    OptionSpec each = spec;
    each.kind = OptionKind::Real;
    text.append("; each ").append(describe_values(each));
  }
  if (!spec.unit.empty() && (spec.numeric() || numbers))
    text.append(" (").append(spec.unit).append(")");
  const std::string def = describe_default(spec);
  if (required)
    text.append(" (required)");
  else if (!def.empty())
    text.append("; default ").append(def);
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) words.emplace_back();
  words.front().insert(0, head.size() < kColumn
                              ? head + std::string(kColumn - head.size(), ' ')
                              : head.append("\n").append(std::string(kColumn, ' ')));
  return wrap_words(words, kColumn);
}

}  // namespace suiboku
