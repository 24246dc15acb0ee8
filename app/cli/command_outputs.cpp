#include "app/cli/command_outputs.hpp"

namespace suiboku::cli {

CommandOutputs::CommandOutputs(const Arguments& args, const std::vector<std::string>& output_flags,
                               const std::vector<std::string>& input_flags) {
  std::vector<std::filesystem::path> inputs(args.positional().begin(), args.positional().end());
  for (const std::string& flag : input_flags)
    if (const auto v = args.value(flag)) inputs.emplace_back(*v);
  std::vector<std::filesystem::path> outputs;
  for (const std::string& flag : output_flags)
    if (const auto v = args.value(flag)) outputs.emplace_back(*v);
  check_output_paths(inputs, outputs);
}

}  // namespace suiboku::cli
