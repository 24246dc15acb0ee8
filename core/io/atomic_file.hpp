// Atomic file writes: the bytes go to a temporary file beside the target, which is then renamed
// over it, so a reader never sees a half-written file and a failure leaves the old file intact.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace suiboku {

// Symbolic links are written through (the link stays); devices and pipes such as /dev/null are
// written in place. Throws Error naming `path` when the directory is missing or the write or
// rename fails.
// Inside an AtomicWriteBatch on the same thread, the file is only staged (see below).
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// All of a group of writes or none: while a batch lives, write_file_atomically() on its thread
// writes each file's temporary beside its target but renames nothing; commit() renames them all
// (renames within a folder do not fail for want of space), and a batch destroyed uncommitted (an
// error part-way) removes its temporaries, leaving every target as it was. Devices and pipes are
// still written at once. Batches do not nest.
class AtomicWriteBatch {
 public:
  AtomicWriteBatch();
  ~AtomicWriteBatch();
  AtomicWriteBatch(const AtomicWriteBatch&) = delete;
  AtomicWriteBatch& operator=(const AtomicWriteBatch&) = delete;
  // Throws Error naming the file whose rename failed (the ones before it are in place).
  void commit();
  // Called by write_file_atomically: temporary `tmp` is to replace `target`.
  void stage(std::string tmp, std::string target);

 private:
  std::vector<std::pair<std::string, std::string>> staged_;
};

// Refuses, before anything is written, an output that is the same file (device and inode) as an
// input or as another output, a directory, or in a folder that does not exist. Throws Error
// naming the output and the reason.
void check_output_paths(const std::vector<std::filesystem::path>& inputs,
                        const std::vector<std::filesystem::path>& outputs);

}  // namespace suiboku
