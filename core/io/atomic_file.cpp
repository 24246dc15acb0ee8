#include "core/io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "core/base/error.hpp"

namespace suiboku {

namespace {

thread_local AtomicWriteBatch* active_batch = nullptr;

// Devices and pipes (/dev/null, /dev/stdout, a FIFO) are written in place: renaming a file over
// them would replace the device node itself.
void write_in_place(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw file_error(path.string(), "write failed");
}

}  // namespace

void write_file_atomically(const std::filesystem::path& requested, std::string_view bytes) {
  std::error_code ec;
  // Write through symbolic links to the file they name, so that the link survives.
  std::filesystem::path path = requested;
  if (std::filesystem::is_symlink(requested, ec)) {
    path = std::filesystem::weakly_canonical(requested, ec);
    if (ec)
      throw file_error(requested.string(), "cannot resolve the symbolic link: " + ec.message());
  }
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    write_in_place(path, bytes);
    return;
  }
  const std::string name = path.string();
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir, ec))
    throw file_error(name, "cannot write: directory " + dir.string() + " does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw file_error(name, "cannot write: is a directory");

  std::string leaf = path.filename().string();
  leaf.insert(0, 1, '.');
  leaf.append(".XXXXXX");
  std::string tmp = (dir / leaf).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    throw file_error(name, std::string("cannot create a temporary file: ") + std::strerror(errno));
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw file_error(name, std::string("write failed: ") + std::strerror(err));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw file_error(name, std::string("write failed: ") + std::strerror(err));
  }
  // mkstemp creates 0600; give the file the usual permissions of a user file.
  ::chmod(tmp.c_str(), 0644);
  if (active_batch != nullptr) {
    active_batch->stage(tmp, name);
    return;
  }
  if (std::rename(tmp.c_str(), name.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw file_error(name, std::string("cannot replace the file: ") + std::strerror(err));
  }
}

AtomicWriteBatch::AtomicWriteBatch() {
  if (active_batch != nullptr) throw Error("internal: atomic write batches do not nest");
  active_batch = this;
}

AtomicWriteBatch::~AtomicWriteBatch() {
  active_batch = nullptr;
  for (const auto& [tmp, target] : staged_) ::unlink(tmp.c_str());
}

void AtomicWriteBatch::stage(std::string tmp, std::string target) {
  staged_.emplace_back(std::move(tmp), std::move(target));
}

void AtomicWriteBatch::commit() {
  active_batch = nullptr;
  while (!staged_.empty()) {
    const auto [tmp, target] = staged_.front();
    staged_.erase(staged_.begin());
    if (std::rename(tmp.c_str(), target.c_str()) != 0) {
      const int err = errno;
      ::unlink(tmp.c_str());
      throw file_error(target, std::string("cannot replace the file: ") + std::strerror(err));
    }
  }
}

namespace {

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

void check_output_paths(const std::vector<std::filesystem::path>& inputs,
                        const std::vector<std::filesystem::path>& outputs) {
  std::vector<std::pair<struct stat, std::string>> taken;  // inputs, then outputs seen
  for (const auto& in : inputs) {
    struct stat st {};
    if (::stat(in.c_str(), &st) == 0) taken.emplace_back(st, "is the input file " + in.string());
  }
  std::error_code ec;
  std::vector<std::filesystem::path> seen;  // outputs that do not exist yet, by resolved path
  for (const auto& out : outputs) {
    const std::string name = out.string();
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(out, ec);
    if (std::find(seen.begin(), seen.end(), resolved) != seen.end())
      throw file_error(name, "refusing to write: is also another output of this command");
    seen.push_back(resolved);
    struct stat st {};
    if (::stat(out.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) throw file_error(name, "cannot write: is a directory");
      for (const auto& [other, why] : taken)
        if (S_ISREG(st.st_mode) && same_file(st, other))
          throw file_error(name, "refusing to write: " + why);
      taken.emplace_back(st, "is also another output of this command");
    }
    const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : ".";
    if (!std::filesystem::is_directory(dir, ec))
      throw file_error(name, "cannot write: folder " + dir.string() + " does not exist");
  }
}

}  // namespace suiboku
