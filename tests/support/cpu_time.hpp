// CPU time, for tests that must show that work was abandoned rather than waited out without
// asserting wall-clock time (which a loaded CI machine stretches at will). CPU time barely moves
// with the machine's load: a child reader killed at a Cancel has used a fraction of what it
// uses when it runs to the end, however busy the machine is.
#pragma once

#include <sys/resource.h>

namespace suiboku::test {

inline double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

// User + system CPU seconds of this process's children that have ended and been waited for
// (the mesh reader's child process, core/io/isolated_call.hpp, once it is reaped).
inline double reaped_children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

// User + system CPU seconds of this process, all its threads.
inline double own_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

}  // namespace suiboku::test
