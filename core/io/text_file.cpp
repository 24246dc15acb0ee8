#include "core/io/text_file.hpp"

#include <fstream>
#include <sstream>

#include "core/base/error.hpp"

namespace suiboku {

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw file_error(path.string(), "no such file");
  if (std::filesystem::is_directory(path, ec)) throw file_error(path.string(), "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path.string(), "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw file_error(path.string(), "cannot be read");
  return text.str();
}

}  // namespace suiboku
