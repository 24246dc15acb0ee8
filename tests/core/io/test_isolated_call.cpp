#include "core/io/isolated_call.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include <unistd.h>

#include "core/base/error.hpp"

using namespace suiboku;
using Clock = std::chrono::steady_clock;

namespace {

std::string error_of(const std::function<std::string()>& work, const IsolatedCallOptions& o = {}) {
  try {
    run_isolated(work, "f.ply", "the reader", o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IsolatedCall, ReturnsTheChildsBytes) {
  const std::string big(1 << 20, 'x');  // larger than a pipe's buffer
  EXPECT_EQ(run_isolated([&] { return big + std::string(1, '\0') + "end"; }, "f", "w"),
            big + std::string(1, '\0') + "end");
}

TEST(IsolatedCall, ErrorsInTheChildKeepTheirMessage) {
  EXPECT_EQ(error_of([]() -> std::string { throw file_error("f.ply", "bad header"); }),
            "f.ply: bad header");
}

TEST(IsolatedCall, ACrashIsAnErrorNamingTheFile) {
  const std::string msg = error_of([]() -> std::string {
    std::raise(SIGSEGV);
    return "";
  });
  EXPECT_EQ(msg.rfind("f.ply: the reader crashed", 0), 0u) << msg;
}

TEST(IsolatedCall, AHangEndsAtTheTimeLimit) {
  IsolatedCallOptions o;
  o.time_limit_s = 0.3;  // the child never ends on its own: only the limit returns here
  const std::string msg = error_of(
      []() -> std::string {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      },
      o);
  EXPECT_NE(msg.find("did not finish"), std::string::npos) << msg;
}

// The child never ends: Cancelled (not the time limit's Error) shows that Cancel killed it.
TEST(IsolatedCall, CancelKillsTheChild) {
  IsolatedCallOptions o;
  o.time_limit_s = 600;
  const auto start = Clock::now();
  o.cancelled = [&] { return Clock::now() - start > std::chrono::milliseconds(200); };
  EXPECT_THROW(run_isolated(
                   []() -> std::string {
                     for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
                   },
                   "f", "w", o),
               Cancelled);
}

// A reader that allocates (and touches) without bound meets the child's address-space limit and
// becomes an "out of memory" Error; the caller's own memory is untouched.
TEST(IsolatedCall, AnUnboundedAllocationIsOutOfMemoryNotTheMachinesOomKiller) {
  IsolatedCallOptions o;
  o.memory_limit_bytes = std::size_t{256} << 20;
  const std::string msg = error_of(
      []() -> std::string {
        std::vector<std::unique_ptr<char[]>> blocks;
        for (int i = 0; i < 64; ++i) {  // 64 × 64 MiB = 4 GiB, touched page by page
          blocks.emplace_back(new char[std::size_t{64} << 20]);
          for (std::size_t k = 0; k < (std::size_t{64} << 20); k += 4096) blocks.back()[k] = 1;
        }
        return "";
      },
      o);
  EXPECT_EQ(msg, "f.ply: the reader ran out of memory (malformed or far too large)");
}

// A handler the caller installed (a sanitizer's or a fuzzer's) does not run in the child: the
// crash is reported as the signal that ended it.
TEST(IsolatedCall, TheChildDiesByItsCrashsSignalWhateverTheCallerHandles) {
  static_cast<void>(std::signal(SIGABRT, [](int) { std::_Exit(0); }));
  const std::string msg = error_of([]() -> std::string { std::abort(); });
  static_cast<void>(std::signal(SIGABRT, SIG_DFL));
  EXPECT_NE(msg.find("crashed on this file (Aborted)"), std::string::npos) << msg;
}

namespace {

// Waits (in the child) for `path` to exist, then answers: the parent's own work comes first.
std::string answer_when_created(const std::filesystem::path& path) {
  while (!std::filesystem::exists(path)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return "seen";
}

std::filesystem::path fresh_marker(const char* name) {
  const auto p = std::filesystem::temp_directory_path() /
                 (std::string(name) + "-" + std::to_string(::getpid()));
  std::filesystem::remove(p);
  return p;
}

}  // namespace

// The constructor returns while the child runs: the child answers only after the caller has done
// something after it (had the constructor waited for the child, the time limit would end it).
TEST(IsolatedCall, TheCallerWorksWhileTheChildRuns) {
  const auto marker = fresh_marker("suiboku-isolated-go");
  IsolatedCallOptions o;
  o.time_limit_s = 20.0;
  IsolatedCall call([&] { return answer_when_created(marker); }, "f", "w", o);
  std::ofstream(marker) << "go";
  EXPECT_EQ(call.result(), "seen");
  EXPECT_THROW(call.result(), Error);  // once only
  std::filesystem::remove(marker);
}

// Destroyed before result(), the call kills its child: the child's late write never happens.
TEST(IsolatedCall, AnAbandonedCallKillsItsChild) {
  const auto marker = fresh_marker("suiboku-isolated-late");
  {
    IsolatedCall call(
        [&] {
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          std::ofstream(marker) << "late";
          return std::string("done");
        },
        "f", "w");
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_FALSE(std::filesystem::exists(marker));
  std::filesystem::remove(marker);
}
