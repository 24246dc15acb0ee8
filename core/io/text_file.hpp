// Reading a whole text file for a parser: Error naming the path when it is missing, a directory
// or unreadable.
#pragma once

#include <filesystem>
#include <string>

namespace suiboku {

std::string read_text_file(const std::filesystem::path& path);

}  // namespace suiboku
