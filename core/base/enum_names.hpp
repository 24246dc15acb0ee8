// The names of an enum's values, as files and flags spell them. An enum opts in with a constexpr
// function `enum_names(E)`, found by argument-dependent lookup, that returns its names in the
// order of its values (0, 1, …); enum_name and parse_enum then serve every such enum.
//
//   enum_name(e)           the name of e
//   parse_enum<E>(name)    the value named `name`, or nothing
//   enum_list<E>()         "a, b, c": the names, for a message that lists what is allowed
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace suiboku {

template <typename E>
constexpr std::string_view enum_name(E value) {
  return enum_names(value)[static_cast<std::size_t>(value)];
}

template <typename E>
constexpr std::optional<E> parse_enum(std::string_view name) {
  const auto names = enum_names(E{});
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

template <typename E>
std::string enum_list() {
  std::string list;
  for (const std::string_view name : enum_names(E{})) {
    if (!list.empty()) list += ", ";
    list += name;
  }
  return list;
}

}  // namespace suiboku
