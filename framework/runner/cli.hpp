#pragma once
// The fracdem command line on CLI11: one CLI::App with a subcommand per
// command (run, check, plugins, ensemble, help), each declaring exactly the
// options it takes, so `fracdem help SUB` lists them and an option of another
// subcommand is refused with the subcommands it belongs to.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ensemble_options.hpp"

namespace fracdem::runner {

struct CommandLine {
  std::string command;  // run, check, plugins, ensemble, help, version
  std::string scene, out, restart, describe, reference, help_topic;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  int threads = 1;
  bool version = false, dry_run = false, profile = false, quiet = false, allow_changes = false, markdown = false;
  EnsembleOptions ensemble;  // the ensemble's own options, parsed into its struct
};

// The values as CLI11 reads them (text), checked against fracdem's bounds after the parse.
struct RawValues {
  std::string threads, seed, realizations, seed_base, jobs;
  std::vector<std::string> grid, set_realization;
};

// The application, its options bound to `c` and `raw`. Exposed for the tests,
// which derive from it what every subcommand's help must list.
std::unique_ptr<CLI::App> make_app(CommandLine& c, RawValues& raw);

// What parsing decided: go on with `c` (exit_status < 0), or exit with
// exit_status after printing `out` on stdout and `err` on stderr.
struct ParseOutcome {
  int exit_status = -1;
  std::string out, err;
};

ParseOutcome parse_command_line(int argc, const char* const* argv, CommandLine& c);

// `fracdem help SUB` and `fracdem SUB --help` (SUB empty: the overview).
std::string help_text(const std::string& sub);

// The names of the subcommands, in the order of the overview.
std::vector<std::string> subcommand_names();

}  // namespace fracdem::runner
