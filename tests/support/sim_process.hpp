// Starting dobot-sim for a test: fork/exec with its stdout piped, the printed port read back, and
// SIGTERM + wait at the end (which makes it write its trace).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace suiboku::test {

class SimProcess {
 public:
  SimProcess(const std::string& binary, const std::vector<std::string>& args);
  ~SimProcess();
  SimProcess(const SimProcess&) = delete;
  SimProcess& operator=(const SimProcess&) = delete;
  const std::string& port() const { return port_; }
  // SIGTERM, then wait; the exit status (or −1).
  int stop();

 private:
  pid_t pid_ = -1;
  std::string port_;
};

}  // namespace suiboku::test
