// An option declared once (MeshLab's RichParameter, Krita's option data): its name in a project
// file, its command-line flag, its kind, unit, range and default, one line of help and the GUI's
// label. Everything that reads, writes, shows or edits the option is built from this one
// declaration — the command line's parser and `--help` (and so the man pages), the project
// reader's validation, the GUI's widgets — so a new option is one declaration beside its options
// struct, and a range cannot differ between two faces.
//
//   key          the field's name in a project (or calibration) file; empty: not stored
//   flag         "--mu"; empty: not on the command line
//   kind         Real or Integer (a closed range), Switch (a flag without a value), Choice (one of
//                `choices`, "a|b|c"), Text or Path
//   value_name   the usage's placeholder ("MU")
//   unit         "%", "mm", "px", "s", "deg" … ; empty for a pure number
//   range        Real/Integer: [min, max], the default, the GUI slider's steps per unit
//   choices      Choice: the values, "a|b|c"; default_text: a non-numeric option's default
//   help         one line for `--help` and the man page
//   label        the GUI's label, marked for translation in the "suiboku::OptionSpec" context
//                (SUIBOKU_TRANSLATE_NOOP), where ui/ looks it up
//
// Plain data, constexpr: core knows no Qt and no command line; app/ and ui/ read the fields.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/option_range.hpp"

// Marks a label for Qt's lupdate (scripts/update_translations.sh names it as an alias of
// QT_TRANSLATE_NOOP, whose first argument is the context); it is the text itself.
#define SUIBOKU_TRANSLATE_NOOP(context, text) text

namespace suiboku {

enum class OptionKind { Real, Integer, Switch, Choice, Text, Path };

struct OptionSpec {
  std::string_view key = {};
  std::string_view flag = {};
  OptionKind kind = OptionKind::Real;
  std::string_view value_name = {};
  std::string_view unit = {};
  OptionRange range = {};
  std::string_view choices = {};       // Choice: "auto|outside|all|none"
  std::string_view default_text = {};  // the default of a non-numeric option, as help shows it
  std::string_view help = {};
  std::string_view label = {};

  constexpr bool takes_value() const { return kind != OptionKind::Switch; }
  constexpr bool numeric() const { return kind == OptionKind::Real || kind == OptionKind::Integer; }
};

// The declarations of a file path and of a switch, which need no more than these.
constexpr OptionSpec path_option(std::string_view flag, std::string_view value_name,
                                 std::string_view help) {
  return {.flag = flag, .kind = OptionKind::Path, .value_name = value_name, .help = help};
}
constexpr OptionSpec switch_option(std::string_view flag, std::string_view help) {
  return {.flag = flag, .kind = OptionKind::Switch, .help = help};
}

// A Choice option's values as prose ("auto, outside, all, none"), and whether `value` is one.
std::string choice_list(const OptionSpec& spec);
bool offers_choice(const OptionSpec& spec, std::string_view value);
// "[10, 1000]", a range as errors and help print it.
std::string range_text(const OptionRange& range);
// "a number in [20, 600]" (or "a whole number", "one of a, b, c"), for errors and help.
std::string describe_values(const OptionSpec& spec);
// The default as help shows it ("160", "0.5"); empty for options without one.
std::string describe_default(const OptionSpec& spec);

// Help text, as `--help` prints it and help2man reads it. `value_name` replaces the option's own
// placeholder where a command names its value ("-o PROJECT.suiboku").
//   option_synopsis    "[--mu MU]", or "--port PATH" when required
//   option_help_line   "  --mu MU   <help>; a number in [10, 1000] (%); default 160", wrapped
//   wrap_words         words joined by spaces, broken before `width` columns, continuation
//                      lines indented by `indent`; ends with a newline
std::string option_synopsis(const OptionSpec& spec, std::string_view value_name = {},
                            bool required = false);
std::string option_help_line(const OptionSpec& spec, std::string_view value_name = {},
                             bool required = false);
std::string wrap_words(const std::vector<std::string>& words, std::size_t indent,
                       std::size_t width = 100);

}  // namespace suiboku
