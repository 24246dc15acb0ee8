// The options registry on the command line (app/cli/command_specs.hpp, app/dobot_sim/
// sim_options.hpp): every command and subcommand of suiboku-cli, and dobot-sim, answers --help
// with status 0 and lists each of its options; the man pages list every option; every number
// outside its declared range and every choice not offered is refused before the command runs,
// naming the flag.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "app/cli/command_specs.hpp"
#include "app/dobot_sim/sim_options.hpp"
#include "tests/cli/cli_run.hpp"

using namespace suiboku;
using suiboku::cli::command_specs;
using suiboku::cli::CommandOption;
using suiboku::cli::CommandSpec;

using suiboku::test::CliRun;

namespace {

CliRun run(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  CliRun r{-1, ""};
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int st = ::pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// The flag as a help line starts it ("  --mu MU   …"), or as roff spells it ("\-\-mu").
bool lists(const std::string& help, std::string_view flag) {
  return help.find("\n  " + std::string(flag) + " ") != std::string::npos ||
         help.find("\n  " + std::string(flag) + "\n") != std::string::npos;
}
std::string roff(std::string_view flag) {
  std::string out;
  for (const char c : flag) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

// A value its declaration refuses: above the range, or a choice not offered.
std::string refused_value(const OptionSpec& o) {
  if (o.kind == OptionKind::Choice) return "not-a-choice";
  return std::to_string(o.range.max + 1.0 + (o.range.max - o.range.min));
}

}  // namespace

TEST(CliOptions, EveryCommandAnswersHelpWithEachOfItsOptions) {
  std::set<std::string> names;
  for (const CommandSpec& c : command_specs()) {
    EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name << " declared twice";
    const CliRun r = suiboku::test::cli(std::string(c.name) + " --help");
    EXPECT_EQ(r.status, 0) << c.name << ": " << r.output;
    EXPECT_EQ(r.output.rfind("usage: suiboku-cli " + std::string(c.name), 0), 0u) << r.output;
    for (const CommandOption& o : c.all_options())
      EXPECT_TRUE(lists(r.output, o.spec->flag)) << c.name << " --help lacks " << o.spec->flag;
    // And the top-level usage names the command.
    EXPECT_NE(suiboku::test::cli("--help").output.find("\n  " + std::string(c.name)),
              std::string::npos)
        << c.name;
  }
  EXPECT_EQ(names.size(), 17u);
  // Help after other arguments, and -h.
  EXPECT_EQ(suiboku::test::cli("paint bunny.ply -o x.suiboku --help").status, 0);
  EXPECT_EQ(suiboku::test::cli("calibrate measure -h").status, 0);
  // A command with steps lists them.
  for (const std::string group : {"calibrate", "experiment"}) {
    const CliRun r = suiboku::test::cli(group + " --help");
    EXPECT_EQ(r.status, 0) << r.output;
    for (const CommandSpec& c : command_specs())
      if (c.name.rfind(group + " ", 0) == 0) {
        EXPECT_NE(r.output.find(std::string(c.name)), std::string::npos) << r.output;
      }
  }
  const CliRun top = suiboku::test::cli("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.output.find("exit status: 0"), std::string::npos) << top.output;
  EXPECT_NE(top.output.find("3 a drawing paused"), std::string::npos) << top.output;
}

TEST(CliOptions, DobotSimAnswersHelpWithEachOfItsOptions) {
  const CliRun r = run(std::string(SUIBOKU_DOBOT_SIM) + " --help");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const OptionSpec* o : sim::sim_options())
    EXPECT_TRUE(lists(r.output, o->flag)) << "dobot-sim --help lacks " << o->flag;
  EXPECT_EQ(run(std::string(SUIBOKU_DOBOT_SIM) + " --version").output,
            "dobot-sim " + std::string(SUIBOKU_VERSION) + "\n");
  EXPECT_EQ(suiboku::test::cli("--version").output,
            "suiboku-cli " + std::string(SUIBOKU_VERSION) + "\n");
}

TEST(CliOptions, TheManPagesListEveryOption) {
  const CliRun cli_page = run("zcat " + std::string(SUIBOKU_MAN_DIR) + "/suiboku-cli.1.gz");
  ASSERT_EQ(cli_page.status, 0) << cli_page.output;
  for (const CommandSpec& c : command_specs()) {
    EXPECT_NE(cli_page.output.find(roff(c.name)), std::string::npos) << c.name;
    for (const CommandOption& o : c.all_options())
      EXPECT_NE(cli_page.output.find(roff(o.spec->flag)), std::string::npos)
          << "man suiboku-cli lacks " << o.spec->flag;
  }
  const CliRun sim_page = run("zcat " + std::string(SUIBOKU_MAN_DIR) + "/dobot-sim.1.gz");
  ASSERT_EQ(sim_page.status, 0) << sim_page.output;
  for (const OptionSpec* o : sim::sim_options())
    EXPECT_NE(sim_page.output.find(roff(o->flag)), std::string::npos)
        << "man dobot-sim lacks " << o->flag;
}

// Each number and choice, on each command that takes it, is held to its declaration before the
// command reads anything: status 2 and a message naming the flag.
TEST(CliOptions, EveryDeclaredValueOutsideItsDeclarationIsRefusedNamingTheFlag) {
  int checked = 0;
  for (const CommandSpec& c : command_specs())
    for (const CommandOption& o : c.all_options()) {
      if (!o.spec->numeric() && o.spec->kind != OptionKind::Choice) continue;
      const std::string flag(o.spec->flag);
      const CliRun r =
          suiboku::test::cli(std::string(c.name) + " " + flag + " " + refused_value(*o.spec));
      EXPECT_EQ(r.status, 2) << c.name << " " << flag << ": " << r.output;
      EXPECT_NE(r.output.find(flag + ": "), std::string::npos) << c.name << ": " << r.output;
      if (o.spec->numeric()) {  // and the lowest value below the range too
        const CliRun low = suiboku::test::cli(std::string(c.name) + " " + flag + " " +
                                              std::to_string(o.spec->range.min - 1.0));
        EXPECT_EQ(low.status, 2) << c.name << " " << flag << ": " << low.output;
      }
      ++checked;
    }
  EXPECT_GT(checked, 40);
  for (const OptionSpec* o : sim::sim_options()) {
    if (!o->numeric() && o->kind != OptionKind::Choice) continue;
    const std::string flag(o->flag);
    const CliRun r = run(std::string(SUIBOKU_DOBOT_SIM) + " " + flag + " " + refused_value(*o));
    EXPECT_EQ(r.status, 2) << flag << ": " << r.output;
    EXPECT_NE(r.output.find(flag + ": "), std::string::npos) << r.output;
  }
}
