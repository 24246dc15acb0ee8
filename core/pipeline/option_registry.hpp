// The registry of core's options (core/base/option_spec.hpp): every option a project file stores
// or the GUI edits, each declared beside its options struct. Faces and tests enumerate it: the
// project reader holds each stored field to its declaration, the GUI builds its sliders from
// them, and a test checks both for every entry (the command line's own options are
// app/cli/command_specs.hpp's).
#pragma once

#include <vector>

#include "core/base/option_spec.hpp"

namespace suiboku {

const std::vector<const OptionSpec*>& core_options();

}  // namespace suiboku
