// The command line from the application itself (make_app): what every
// subcommand's help must list and what every other subcommand must refuse is
// derived from the options CLI11 holds, so the tests cannot drift from them.

#include <gtest/gtest.h>

#include <set>

#include "cli.hpp"
#include "harness.hpp"

using namespace fracdem;
using namespace fracdem::runner;
using namespace fracdem::test;

namespace {

struct Parsed {
  ParseOutcome outcome;
  CommandLine c;
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "fracdem");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  Parsed p;
  p.outcome = parse_command_line(static_cast<int>(argv.size()), argv.data(), p.c);
  return p;
}

// Every option's names as typed ("--threads", "-h"), per subcommand.
std::map<std::string, std::vector<const CLI::Option*>> options_by_subcommand(const CLI::App& app) {
  std::map<std::string, std::vector<const CLI::Option*>> by;
  for (const CLI::App* s : app.get_subcommands({}))
    for (const CLI::Option* o : s->get_options()) by[s->get_name()].push_back(o);
  return by;
}

std::string typed_name(const CLI::Option* o) {
  if (!o->get_lnames().empty()) return "--" + o->get_lnames().front();
  if (!o->get_snames().empty()) return "-" + o->get_snames().front();
  return o->get_name();  // a positional
}

// The arguments a subcommand needs to parse at all (its required positionals and options).
std::vector<std::string> minimal(const std::string& sub) {
  if (sub == "run" || sub == "check") return {sub, "scene.yaml"};
  if (sub == "ensemble") return {sub, "scene.yaml", "--realizations", "2"};
  return {sub};
}

}  // namespace

TEST(CommandLine, EverySubcommandsHelpListsEveryOptionWithItsDescription) {
  CommandLine c;
  RawValues raw;
  auto app = make_app(c, raw);
  const auto by = options_by_subcommand(*app);
  ASSERT_EQ(by.size(), subcommand_names().size());
  for (const auto& sub : subcommand_names()) {
    const std::string help = help_text(sub);
    ASSERT_TRUE(by.count(sub)) << sub;
    for (const CLI::Option* o : by.at(sub)) {
      const std::string name = typed_name(o);
      EXPECT_NE(help.find(name), std::string::npos) << "fracdem help " << sub << " does not list " << name << "\n" << help;
      EXPECT_FALSE(o->get_description().empty()) << sub << " " << name << " has no description";
      EXPECT_NE(help.find(o->get_description()), std::string::npos) << sub << " " << name << ": description not shown";
    }
    // The binary prints the same text for `help SUB` and `SUB --help`, on stdout, with exit 0.
    int status = -1;
    const std::string by_help = run_command(fracdem_binary() + " help " + sub + " 2>/dev/null", status);
    EXPECT_EQ(status, 0) << sub;
    EXPECT_EQ(by_help, help) << "fracdem help " << sub;
    const std::string by_flag = run_command(fracdem_binary() + " " + sub + " --help 2>/dev/null", status);
    EXPECT_EQ(status, 0) << sub;
    EXPECT_EQ(by_flag, help) << "fracdem " << sub << " --help";
  }
  // The overview names every subcommand.
  int status = -1;
  const std::string overview = run_command(fracdem_binary() + " --help", status);
  EXPECT_EQ(status, 0);
  for (const auto& sub : subcommand_names()) EXPECT_NE(overview.find("  " + sub + " "), std::string::npos) << sub;
  EXPECT_EQ(run_command(fracdem_binary() + " help", status), overview);
}

TEST(CommandLine, EveryOptionIsRefusedWhereItDoesNotApply) {
  CommandLine c;
  RawValues raw;
  auto app = make_app(c, raw);
  const auto by = options_by_subcommand(*app);
  std::map<std::string, const CLI::Option*> all;  // every named option of any subcommand
  for (const auto& [sub, opts] : by)
    for (const CLI::Option* o : opts)
      if (!o->get_lnames().empty()) all.emplace(typed_name(o), o);
  int refusals = 0;
  for (const auto& sub : subcommand_names()) {
    std::set<std::string> own;
    for (const CLI::Option* o : by.at(sub)) own.insert(typed_name(o));
    for (const auto& [name, o] : all) {
      if (own.count(name)) continue;
      std::vector<std::string> args = minimal(sub);
      args.push_back(name);
      if (o->get_type_size() != 0) args.push_back("3");  // an option with a value
      const Parsed p = parse(args);
      EXPECT_EQ(p.outcome.exit_status, 1) << sub << " " << name;
      EXPECT_NE(p.outcome.err.find("fracdem " + sub + " does not take " + name), std::string::npos)
          << sub << " " << name << ": " << p.outcome.err;
      EXPECT_EQ(p.outcome.err.rfind("fracdem: error: ", 0), 0u) << p.outcome.err;
      ++refusals;
    }
  }
  EXPECT_GE(refusals, 40) << "too few options refused for the loop to mean much";
  // An option no subcommand has, and one positional too many.
  Parsed p = parse({"run", "scene.yaml", "--frobnicate"});
  EXPECT_EQ(p.outcome.exit_status, 1);
  EXPECT_NE(p.outcome.err.find("unknown option '--frobnicate' for fracdem run"), std::string::npos) << p.outcome.err;
  p = parse({"check", "a.yaml", "b.yaml"});
  EXPECT_EQ(p.outcome.exit_status, 1);
  EXPECT_NE(p.outcome.err.find("unexpected argument 'b.yaml'"), std::string::npos) << p.outcome.err;
}

// The cases of the issue, through the binary: refused before anything is read.
TEST(CommandLine, TheBinaryRefusesOptionsOfOtherSubcommands) {
  const std::string scene = source_dir() + "/scenes/beam_cantilever.yaml";
  int status = -1;
  std::string out = run_command(fracdem_binary() + " check " + scene + " --profile --threads 4", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("fracdem check does not take --profile"), std::string::npos) << out;
  out = run_command(fracdem_binary() + " plugins --seed 3 --dry-run", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("fracdem plugins does not take --seed"), std::string::npos) << out;
  out = run_command(fracdem_binary() + " check " + scene + " --restart foo", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("fracdem check does not take --restart"), std::string::npos) << out;
  EXPECT_EQ(out.find("checkpoint"), std::string::npos) << "it tried to read a checkpoint: " << out;
  out = run_command(fracdem_binary(), status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("missing command"), std::string::npos) << out;
  out = run_command(fracdem_binary() + " frobnicate", status);
  EXPECT_EQ(status, 1) << out;
  // Refused first, even where the subcommand also lacks its SCENE.
  out = run_command(fracdem_binary() + " check --restart foo", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("fracdem check does not take --restart"), std::string::npos) << out;
}

TEST(CommandLine, VersionWithShortAndLongFlag) {
  for (const char* flag : {" -V", " --version"}) {
    int status = -1;
    const std::string out = run_command(fracdem_binary() + flag, status);
    EXPECT_EQ(status, 0) << flag;
    EXPECT_EQ(out.rfind("fracdem ", 0), 0u) << out;
    EXPECT_NE(out.find("source revision "), std::string::npos) << out;
    EXPECT_NE(out.find("kernel ABI "), std::string::npos) << out;
  }
}

TEST(CommandLine, ValuesKeepTheirBoundsAndRepeatedOptionsAddUp) {
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const std::vector<Case> bad = {
      {{"run", "s.yaml", "--threads", "0"}, "--threads expects a whole number from 1 to 1024, found '0'"},
      {{"run", "s.yaml", "--threads", "1025"}, "--threads expects a whole number from 1 to 1024, found '1025'"},
      {{"run", "s.yaml", "--threads", "two"}, "--threads expects a whole number from 1 to 1024, found 'two'"},
      {{"run", "s.yaml", "--seed", "-1"}, "--seed expects a whole number >= 0, found '-1'"},
      {{"run", "s.yaml", "--out"}, "--out needs a value"},
      {{"run"}, "missing SCENE"},
      {{"run", "s.yaml", "--allow-changes"}, "--allow-changes applies only to a run from a checkpoint"},
      {{"check"}, "SCENE is required"},
      {{"ensemble", "s.yaml"}, "missing --realizations N"},
      {{"ensemble", "s.yaml", "--realizations", "0"}, "--realizations expects a whole number from 1 to 1e8, found '0'"},
      {{"ensemble", "s.yaml", "--realizations", "2", "--jobs", "4097"}, "--jobs expects a whole number from 1 to 4096"},
      {{"ensemble", "s.yaml", "--realizations", "2", "--threads", "0"}, "--threads expects a whole number from 1 to 1024"},
      {{"ensemble", "s.yaml", "--realizations", "2", "--seed-base", "x"}, "--seed-base expects a whole number >= 0"},
      {{"ensemble", "s.yaml", "--realizations", "2", "--set-realization", "2:k=1"}, "names no realisation"},
      {{"ensemble", "s.yaml", "--realizations", "2", "--set-realization", "k=1"}, "--set-realization expects K:key.path=value"},
      {{"help", "frob"}, "help frob: no such command"},
  };
  for (const Case& k : bad) {
    const Parsed p = parse(k.args);
    std::string line;
    for (const auto& a : k.args) line += a + " ";
    EXPECT_EQ(p.outcome.exit_status, 1) << line;
    EXPECT_NE(p.outcome.err.find(k.message), std::string::npos) << line << ": " << p.outcome.err;
  }
  Parsed p = parse({"run", "--set", "a=1", "s.yaml", "--set=b.c=2", "--seed", "7", "--threads=3", "--out", "o"});
  ASSERT_EQ(p.outcome.exit_status, -1) << p.outcome.err;
  EXPECT_EQ(p.c.command, "run");
  EXPECT_EQ(p.c.scene, "s.yaml");
  EXPECT_EQ(p.c.sets, (std::vector<std::string>{"a=1", "b.c=2"}));
  EXPECT_EQ(p.c.seed, std::optional<std::uint64_t>(7));
  EXPECT_EQ(p.c.threads, 3);
  EXPECT_EQ(p.c.out, "o");
  p = parse({"ensemble", "s.yaml", "--realizations", "3", "--set-realization", "1:k=2", "--set-realization", "1:m=3",
             "--grid", "bonds[0].k=1,2", "--grid", "seed=[1, 2],3", "--no-plots", "--quiet", "--jobs", "2"});
  ASSERT_EQ(p.outcome.exit_status, -1) << p.outcome.err;
  const EnsembleOptions& e = p.c.ensemble;
  EXPECT_EQ(e.realizations, 3);
  EXPECT_EQ(e.realization_sets.at(1), (std::vector<std::string>{"k=2", "m=3"}));
  ASSERT_EQ(e.grid.size(), 2u);
  EXPECT_EQ(e.grid[0].values, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(e.grid[1].values.size(), 2u);
  EXPECT_FALSE(e.plots);
  EXPECT_TRUE(e.quiet);
  EXPECT_EQ(e.jobs, 2);
  p = parse({"run", "--restart", "ck", "--allow-changes"});
  ASSERT_EQ(p.outcome.exit_status, -1) << p.outcome.err;
  EXPECT_TRUE(p.c.scene.empty());
}
