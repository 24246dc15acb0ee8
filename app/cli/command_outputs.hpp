// A command's outputs, all or none. Constructed before any work, it refuses an output
// that is one of the command's input files (same device and inode) or another output, or whose
// folder is missing; then every atomic write the command makes is staged until commit(), so an
// error part-way leaves every output as it was (core/io/atomic_file.hpp).
#pragma once

#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "core/io/atomic_file.hpp"

namespace suiboku::cli {

class CommandOutputs {
 public:
  // Inputs: every positional argument and the values of `input_flags`; outputs: the values of
  // `output_flags` that are present.
  CommandOutputs(const Arguments& args, const std::vector<std::string>& output_flags,
                 const std::vector<std::string>& input_flags = {});
  void commit() { batch_.commit(); }

 private:
  AtomicWriteBatch batch_;
};

}  // namespace suiboku::cli
