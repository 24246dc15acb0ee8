// Runs suiboku-cli (SUIBOKU_CLI, set by the CLI tests' target) with arguments, for the CLI tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace suiboku::test {

struct CliRun {
  int status;
  std::string output;  // stdout and stderr together
};

inline CliRun cli(const std::string& args) {
  const std::string cmd = std::string(SUIBOKU_CLI) + " " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  CliRun r{-1, ""};
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace suiboku::test
