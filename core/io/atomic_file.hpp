// Atomic file writes: the bytes go to a temporary file beside the target, which is then renamed
// over it, so a reader never sees a half-written file and a failure leaves the old file intact.
#pragma once

#include <filesystem>
#include <string_view>

namespace suiboku {

// Symbolic links are written through (the link stays); devices and pipes such as /dev/null are
// written in place. Throws Error naming `path` when the directory is missing or the write or
// rename fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace suiboku
