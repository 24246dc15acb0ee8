// SHA-256 of a file's bytes as 64 lowercase hex digits (OpenSSL's EVP digest), for the project
// file's record of which mesh it was made from. Throws Error naming the file when it cannot be
// read.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace suiboku {

std::string sha256_file(const std::filesystem::path& path);
std::string sha256_bytes(std::string_view bytes);

}  // namespace suiboku
