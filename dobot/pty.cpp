#include "dobot/pty.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/base/error.hpp"

namespace suiboku::dobot {
namespace {

Error system_error(const std::string& what) {
  return Error(what + ": " + std::strerror(errno));
}

void make_raw(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) throw system_error("pseudo-terminal attributes");
  cfmakeraw(&t);
  cfsetispeed(&t, B115200);
  cfsetospeed(&t, B115200);
  if (tcsetattr(fd, TCSANOW, &t) != 0) throw system_error("pseudo-terminal raw mode");
}

}  // namespace

PseudoTerminal::PseudoTerminal() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0) throw system_error("posix_openpt");
  if (grantpt(master_) != 0 || unlockpt(master_) != 0) throw system_error("grantpt/unlockpt");
  const char* name = ptsname(master_);
  if (!name) throw system_error("ptsname");
  slave_path_ = name;
  slave_keepalive_ = ::open(name, O_RDWR | O_NOCTTY);
  if (slave_keepalive_ < 0) throw system_error("open " + slave_path_);
  make_raw(slave_keepalive_);
  make_raw(master_);
}

PseudoTerminal::~PseudoTerminal() {
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
  if (master_ >= 0) ::close(master_);
}

std::vector<std::uint8_t> PseudoTerminal::read(int timeout_ms) {
  std::vector<std::uint8_t> out;
  pollfd p{master_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0 || !(p.revents & POLLIN)) return out;
  std::uint8_t buf[4096];
  const ssize_t n = ::read(master_, buf, sizeof buf);
  if (n > 0) out.assign(buf, buf + n);
  return out;
}

void PseudoTerminal::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw system_error("write to the pseudo-terminal");
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace suiboku::dobot
