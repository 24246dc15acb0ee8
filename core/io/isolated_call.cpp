#include "core/io/isolated_call.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <utility>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

void write_all(int fd, const std::string& bytes) {
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent gave up on us
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// The process's address space now, bytes (/proc/self/statm's first field, in pages).
std::size_t address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// The child's address-space limit, computed in the caller before fork(): the child of a
// multi-threaded caller should do no more than the work (no file reading, no locale).
rlim_t child_address_limit(const IsolatedCallOptions& o) {
  std::size_t growth = o.memory_limit_bytes;
  if (growth == 0)
    growth = static_cast<std::size_t>(::sysconf(_SC_PHYS_PAGES)) *
             static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) / 2;
  return static_cast<rlim_t>(address_space_bytes() + growth);
}

// In the child, before the work: crashes kill it by their signal, allocation is bounded.
void confine_child(rlim_t address_limit) {
  for (const int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGTRAP}) ::signal(sig, SIG_DFL);
  if (kAddressSanitizer) return;
  const rlimit r{address_limit, address_limit};
  ::setrlimit(RLIMIT_AS, &r);
}

// In the child: 'O' + result, or 'E' + message; never returns.
[[noreturn]] void run_child(int fd, const std::function<std::string()>& work, rlim_t address_limit,
                            const std::string& name, const std::string& what) {
  confine_child(address_limit);
  std::string reply;
  try {
    reply = work();
    reply.insert(reply.begin(), 'O');
  } catch (const std::bad_alloc&) {
    reply = "E" + name + ": " + what + " ran out of memory (malformed or far too large)";
  } catch (const std::exception& e) {
    reply = std::string("E") + e.what();
  } catch (...) {
    reply = "Eunknown failure";
  }
  write_all(fd, reply);
  ::close(fd);
  ::_exit(0);
}

void kill_child(pid_t pid) {
  ::kill(pid, SIGKILL);
  while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
  }
}

using Clock = std::chrono::steady_clock;

// Reads the child's reply until EOF, polling `cancelled` and the clock.
std::string read_reply(int fd, pid_t pid, const std::string& name, const std::string& what,
                       const IsolatedCallOptions& o, Clock::time_point deadline) {
  std::string reply;
  char buffer[1 << 16];
  for (;;) {
    if (o.cancelled && o.cancelled()) {
      kill_child(pid);
      throw Cancelled();
    }
    if (Clock::now() > deadline) {
      kill_child(pid);
      throw file_error(name, what + " did not finish within " +
                                 std::to_string(static_cast<int>(o.time_limit_s)) +
                                 " s (malformed or far too large)");
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 50);
    if (ready < 0 && errno != EINTR) {
      kill_child(pid);
      throw file_error(name, std::string("cannot wait for ") + what + ": " + std::strerror(errno));
    }
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return reply;
    reply.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

std::string run_isolated(const std::function<std::string()>& work, const std::string& name,
                         const std::string& what, const IsolatedCallOptions& options) {
  return IsolatedCall(work, name, what, options).result();
}

IsolatedCall::IsolatedCall(const std::function<std::string()>& work, std::string name,
                           std::string what, IsolatedCallOptions options)
    : name_(std::move(name)), what_(std::move(what)), options_(std::move(options)) {
  int fds[2];
  if (::pipe(fds) != 0)
    throw file_error(name_, std::string("cannot start ") + what_ + ": " + std::strerror(errno));
  const rlim_t address_limit = child_address_limit(options_);
  deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(options_.time_limit_s));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw file_error(name_, std::string("cannot start ") + what_ + ": " + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], work, address_limit, name_, what_);
  }
  ::close(fds[1]);
  fd_ = fds[0];
  pid_ = pid;
}

IsolatedCall::IsolatedCall(IsolatedCall&& other) noexcept
    : name_(std::move(other.name_)),
      what_(std::move(other.what_)),
      options_(std::move(other.options_)),
      deadline_(other.deadline_),
      fd_(std::exchange(other.fd_, -1)),
      pid_(std::exchange(other.pid_, -1)) {}

IsolatedCall::~IsolatedCall() {
  if (pid_ > 0) kill_child(pid_);
  if (fd_ >= 0) ::close(fd_);
}

std::string IsolatedCall::result() {
  if (pid_ <= 0) throw Error(name_ + ": " + what_ + " was already waited for");
  std::string reply;
  try {
    reply = read_reply(fd_, pid_, name_, what_, options_, deadline_);
  } catch (...) {
    pid_ = -1;  // read_reply killed and reaped it
    throw;
  }
  ::close(std::exchange(fd_, -1));
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (WIFSIGNALED(status))
    throw file_error(name_, what_ + " crashed on this file (" + ::strsignal(WTERMSIG(status)) +
                                "): it is malformed");
  if (reply.empty() || (reply[0] != 'O' && reply[0] != 'E'))
    throw file_error(name_, what_ + " ended without an answer (exit status " +
                                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  if (reply[0] == 'E') throw Error(reply.substr(1));
  return reply.substr(1);
}

}  // namespace suiboku
