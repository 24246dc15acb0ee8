// Runs a function that may crash or hang on hostile input (a third-party file reader) in a
// forked child process, so that the caller can abandon it safely: a crash becomes an Error, a
// Cancel or a time limit kills the child within one poll interval (50 ms), and nothing the child
// did to its memory reaches the caller. The child's result travels back as bytes over a pipe.
//
// Why a process, not a thread: a reader such as assimp cannot be interrupted, and a thread stuck
// in it (or one that corrupted the heap) cannot be stopped or trusted; a child can be killed.
// The child runs only the given function and _exit()s; after fork() in a multi-threaded caller it
// must not need a lock another thread held, which holds for a self-contained reader (malloc is
// fork-safe in glibc). Should it ever block, the time limit or Cancel still ends it.
//
// The child dies by the signal of its crash (handlers the caller installed — a sanitizer's, a
// fuzzer's — are reset), and its address space may grow by memory_limit_bytes at most, so a file
// that makes the reader allocate without bound is an "out of memory" Error, not the machine's
// OOM killer at work (not under AddressSanitizer, whose shadow memory needs the whole space).
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace suiboku {

// Thrown when `cancelled` returned true; not an Error: nothing is wrong with the input.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

struct IsolatedCallOptions {
  std::function<bool()> cancelled;  // polled every 50 ms; true kills the child
  double time_limit_s = 60.0;       // then the child is killed and an Error names `name`
  // Growth of the child's address space over the caller's; 0: half the physical memory.
  std::size_t memory_limit_bytes = 0;
};

// Returns what `work` returned in the child. An Error (or other exception) thrown there is
// rethrown here as Error with its message; a crash or the time limit is an Error naming `name`
// and `what` ("the mesh reader").
std::string run_isolated(const std::function<std::string()>& work, const std::string& name,
                         const std::string& what, const IsolatedCallOptions& options = {});

// run_isolated() in two halves, so the caller can do its own work while the child runs (the CLI
// loads the simplifier while the mesh is read): the constructor forks the child, result() waits
// for it as run_isolated() does (the time limit counts from the fork). Destroyed without
// result(), it kills the child. result() may be called once.
class IsolatedCall {
 public:
  IsolatedCall(const std::function<std::string()>& work, std::string name, std::string what,
               IsolatedCallOptions options = {});
  ~IsolatedCall();
  IsolatedCall(IsolatedCall&& other) noexcept;
  IsolatedCall& operator=(IsolatedCall&&) = delete;
  IsolatedCall(const IsolatedCall&) = delete;
  IsolatedCall& operator=(const IsolatedCall&) = delete;

  std::string result();

 private:
  std::string name_, what_;
  IsolatedCallOptions options_;
  std::chrono::steady_clock::time_point deadline_;
  int fd_ = -1;
  int pid_ = -1;  // -1 once reaped
};

}  // namespace suiboku
