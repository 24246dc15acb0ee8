#include "dobot/transport.hpp"

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/base/error.hpp"

namespace suiboku::dobot {
namespace {

class TtyLink final : public Link {
 public:
  explicit TtyLink(const std::string& path)
      : path_(path), fd_(::open(path.c_str(), O_RDWR | O_NOCTTY)) {
    if (fd_ < 0) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
    termios t{};
    if (tcgetattr(fd_, &t) != 0) {
      ::close(fd_);
      throw file_error(path, "not a terminal");
    }
    cfmakeraw(&t);
    cfsetispeed(&t, B115200);
    cfsetospeed(&t, B115200);
    tcsetattr(fd_, TCSANOW, &t);
  }
  ~TtyLink() override { ::close(fd_); }
  void write(std::span<const std::uint8_t> b) override {
    std::size_t done = 0;
    while (done < b.size()) {
      const ssize_t n = ::write(fd_, b.data() + done, b.size() - done);
      if (n < 0) {
        if (errno == EINTR || errno == EAGAIN) continue;
        throw file_error(path_, std::string("write failed: ") + std::strerror(errno));
      }
      done += static_cast<std::size_t>(n);
    }
  }
  std::vector<std::uint8_t> read(int timeout_ms) override {
    std::vector<std::uint8_t> out;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r <= 0) return out;
    if (p.revents & (POLLHUP | POLLERR)) throw file_error(path_, "the port went away");
    std::uint8_t buf[4096];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) out.assign(buf, buf + n);
    return out;
  }
  std::string name() const override { return path_; }

 private:
  std::string path_;
  int fd_;
};

class SerialLink final : public Link {
 public:
  SerialLink(const std::string& path, sp_port* port) : path_(path), port_(port) {
    if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK || sp_set_baudrate(port_, 115200) != SP_OK ||
        sp_set_bits(port_, 8) != SP_OK || sp_set_parity(port_, SP_PARITY_NONE) != SP_OK ||
        sp_set_stopbits(port_, 1) != SP_OK ||
        sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE) != SP_OK) {
      const std::string why = sp_last_error_message();
      sp_free_port(port_);
      throw file_error(path, "cannot open at 115200 8N1: " + why);
    }
  }
  ~SerialLink() override {
    sp_close(port_);
    sp_free_port(port_);
  }
  void write(std::span<const std::uint8_t> b) override {
    if (sp_blocking_write(port_, b.data(), b.size(), 1000) != static_cast<int>(b.size()))
      throw file_error(path_, "write failed or timed out");
  }
  std::vector<std::uint8_t> read(int timeout_ms) override {
    std::uint8_t buf[4096];
    const int n = sp_blocking_read_next(port_, buf, sizeof buf,
                                        static_cast<unsigned>(std::max(timeout_ms, 1)));
    if (n < 0) throw file_error(path_, "read failed");
    return {buf, buf + n};
  }
  std::string name() const override { return path_; }

 private:
  std::string path_;
  sp_port* port_;
};

}  // namespace

std::unique_ptr<Link> open_link(const std::string& path) {
  sp_port* port = nullptr;
  if (sp_get_port_by_name(path.c_str(), &port) == SP_OK)
    return std::make_unique<SerialLink>(path, port);
  return std::make_unique<TtyLink>(path);
}

std::vector<PortInfo> list_ports() {
  std::vector<PortInfo> out;
  sp_port** list = nullptr;
  if (sp_list_ports(&list) != SP_OK) return out;
  for (int i = 0; list[i]; ++i) {
    PortInfo p;
    p.name = sp_get_port_name(list[i]);
    if (const char* d = sp_get_port_description(list[i])) p.description = d;
    if (sp_get_port_transport(list[i]) == SP_TRANSPORT_USB)
      sp_get_port_usb_vid_pid(list[i], &p.vid, &p.pid);
    p.likely_magician = p.vid == 0x10C4 || p.vid == 0x1A86;
    out.push_back(p);
  }
  sp_free_port_list(list);
  return out;
}

}  // namespace suiboku::dobot
