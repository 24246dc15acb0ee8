#include "core/io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "core/base/error.hpp"

namespace suiboku {

namespace {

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
  if (std::rename(tmp.c_str(), name.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw file_error(name, std::string("cannot replace the file: ") + std::strerror(err));
  }
}

}  // namespace suiboku
