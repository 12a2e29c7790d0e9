#include "cli.hpp"

#include <cerrno>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>

#include "ensemble_sweep.hpp"
#include "fracdem/version.hpp"

namespace fracdem::runner {

namespace {

constexpr int kExitOk = 0, kExitUsage = 1;

const char* const kOverview =
    "fracdem: plane discrete element simulations of damage and fracture.\n"
    "'fracdem help COMMAND' (or 'fracdem COMMAND --help') lists a command's options.";

// Options with a value take exactly one per occurrence (CLI11 would let a
// vector option swallow the SCENE that follows it); repeated, they add up.
CLI::Option* one_each(CLI::Option* o) { return o->allow_extra_args(false); }

void add_set(CLI::App* a, std::vector<std::string>& sets) {
  one_each(a->add_option("--set", sets,
                         "override one scene parameter, e.g. --set integrator.dt=0.01 or 'bonds[0].k=2'; "
                         "repeatable, applied in order"))
      ->type_name("KEY.PATH=VALUE");
}

void add_threads(CLI::App* a, std::string& v, const char* what) {
  a->add_option("--threads", v, what)->type_name("N");
}

std::optional<long long> whole(const std::string& v, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end || errno || x < lo || x > hi) return std::nullopt;
  return x;
}

std::optional<std::uint64_t> unsigned_whole(const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long x = std::strtoull(v.c_str(), &end, 10);
  if (v.empty() || *end || errno || v[0] == '-' || v[0] == '+') return std::nullopt;
  return x;
}

// The bounds CLI11 does not know; "" when every value is in range.
std::string check_values(const CLI::App& app, CommandLine& c, const RawValues& raw) {
  auto given = [&](const char* sub, const char* opt) {
    const CLI::App* s = app.get_subcommand(sub);
    return s->parsed() && s->get_option(opt)->count() > 0;
  };
  const bool ensemble = c.command == "ensemble";
  if ((c.command == "run" || ensemble) && given(c.command.c_str(), "--threads")) {
    auto t = whole(raw.threads, 1, 1024);
    if (!t) return "--threads expects a whole number from 1 to 1024, found '" + raw.threads + "'";
    (ensemble ? c.ensemble.threads : c.threads) = static_cast<int>(*t);
  }
  if (c.command == "run" && given("run", "--seed")) {
    auto s = unsigned_whole(raw.seed);
    if (!s) return "--seed expects a whole number >= 0, found '" + raw.seed + "'";
    c.seed = *s;
  }
  if (c.command == "run" && c.allow_changes && c.restart.empty())
    return "--allow-changes applies only to a run from a checkpoint: give --restart CHECKPOINT too";
  if (c.command == "run" && c.scene.empty() && c.restart.empty()) return "missing SCENE (or --restart CHECKPOINT)";
  if (!ensemble) return "";
  EnsembleOptions& o = c.ensemble;
  if (given("ensemble", "--realizations")) {
    auto n = whole(raw.realizations, 1, 100000000);
    if (!n) return "--realizations expects a whole number from 1 to 1e8, found '" + raw.realizations + "'";
    o.realizations = static_cast<long>(*n);
  }
  if (given("ensemble", "--seed-base")) {
    auto s = unsigned_whole(raw.seed_base);
    if (!s) return "--seed-base expects a whole number >= 0, found '" + raw.seed_base + "'";
    o.seed_base = *s;
  }
  if (given("ensemble", "--jobs")) {
    auto j = whole(raw.jobs, 1, 4096);
    if (!j) return "--jobs expects a whole number from 1 to 4096, found '" + raw.jobs + "'";
    o.jobs = static_cast<int>(*j);
  }
  for (const auto& g : raw.grid) {
    GridAxis axis;
    std::string err;
    if (!parse_grid_axis(g, axis, err)) return err;
    o.grid.push_back(std::move(axis));
  }
  for (const auto& v : raw.set_realization) {
    const auto colon = v.find(':');
    auto idx = colon == std::string::npos ? std::nullopt : whole(v.substr(0, colon), 0, 100000000);
    if (!idx || colon + 1 >= v.size())
      return "--set-realization expects K:key.path=value (K the realisation's index), found '" + v + "'";
    o.realization_sets[static_cast<long>(*idx)].push_back(v.substr(colon + 1));
  }
  if (o.scene.empty()) return "missing SCENE";
  if (o.realizations < 0) return "missing --realizations N";
  for (const auto& [k, _] : o.realization_sets)
    if (k >= o.realizations)
      return "--set-realization " + std::to_string(k) + ":… names no realisation (indices run from 0 to " +
             std::to_string(o.realizations - 1) + ")";
  return "";
}

// Every option name ("--threads", "-V") and the subcommands that take it.
std::map<std::string, std::set<std::string>> option_owners(const CLI::App& app) {
  std::map<std::string, std::set<std::string>> owners;
  for (const CLI::App* s : app.get_subcommands({}))
    for (const CLI::Option* o : s->get_options()) {
      for (const auto& l : o->get_lnames()) owners["--" + l].insert(s->get_name());
      for (const auto& n : o->get_snames()) owners["-" + n].insert(s->get_name());
    }
  for (const CLI::Option* o : app.get_options())
    for (const auto& l : o->get_lnames()) owners["--" + l].insert("fracdem");
  return owners;
}

// What is wrong with the arguments a subcommand did not take: an option of
// another subcommand (named with those it belongs to), an unknown option, or
// a positional argument too many.
std::string refuse_extras(const CLI::App& app, const std::string& sub, const std::vector<std::string>& extras) {
  const auto owners = option_owners(app);
  const std::string who = sub.empty() ? "fracdem" : "fracdem " + sub;
  for (const auto& x : extras) {
    if (x.size() < 2 || x[0] != '-') continue;
    const std::string name = x.substr(0, x.find('='));
    auto it = owners.find(name);
    if (it == owners.end())
      return "unknown option '" + name + "' for " + who + "; 'fracdem help" + (sub.empty() ? "" : " " + sub) +
             "' lists its options";
    std::string list;
    for (const auto& o : it->second) list += (list.empty() ? "" : ", ") + (o == "fracdem" ? o : "fracdem " + o);
    return who + " does not take " + name + " (an option of " + list + "); 'fracdem help" +
           (sub.empty() ? "" : " " + sub) + "' lists its options";
  }
  if (sub.empty())
    return "unknown command '" + extras.front() + "'; the commands are run, check, plugins, ensemble, help";
  return "unexpected argument '" + extras.front() + "' for " + who;
}

}  // namespace

std::vector<std::string> subcommand_names() { return {"run", "check", "plugins", "ensemble", "help"}; }

std::unique_ptr<CLI::App> make_app(CommandLine& c, RawValues& raw) {
  auto app = std::make_unique<CLI::App>(kOverview, "fracdem");
  app->require_subcommand(0, 1);
  app->add_flag("-V,--version", c.version, "print fracdem's version, source revision and kernel ABI, and exit");
  app->get_formatter()->column_width(34);

  CLI::App* run = app->add_subcommand("run", "run a scene, writing its outputs into a folder");
  run->add_option("SCENE", c.scene, "the scene file (YAML); optional with --restart, whose checkpoint holds one")
      ->type_name("");
  run->add_option("--out", c.out, "output folder (default runs/<scene name>, or the checkpoint's run folder)")
      ->type_name("DIR");
  add_set(run, c.sets);
  add_threads(run, raw.threads, "OpenMP threads, 1 to 1024 (default 1)");
  run->add_option("--seed", raw.seed, "random seed, a whole number >= 0, in place of the scene's 'seed'")
      ->type_name("S");
  run->add_flag("--dry-run", c.dry_run, "build the scene and print the pipeline; run no step, write nothing");
  run->add_flag("--profile", c.profile, "print (and record in run.json) the wall time of every stage at the end");
  run->add_flag("--quiet", c.quiet, "no progress line and no final line on the terminal (run.log still has them)");
  run->add_option("--restart", c.restart,
                  "continue from a checkpoint: a .fdc file, or a folder whose newest readable one is taken")
      ->type_name("CHECKPOINT");
  run->add_flag("--allow-changes", c.allow_changes,
                "with --restart: accept a scene that differs from the checkpoint's in what may change");

  CLI::App* check = app->add_subcommand("check", "load and validate a scene and build it; run nothing");
  check->add_option("SCENE", c.scene, "the scene file (YAML)")->required()->type_name("");
  add_set(check, c.sets);

  CLI::App* plugins = app->add_subcommand("plugins", "list the plugins found, or describe one");
  plugins->add_option("--describe", c.describe, "print one plugin's parameters and documentation")->type_name("NAME");
  plugins->add_flag("--markdown", c.markdown, "print the parameter reference of every plugin as Markdown");
  plugins->add_option("--reference", c.reference, "write one reference page per plugin into DIR (scripts/gen-docs)")
      ->type_name("DIR");

  EnsembleOptions& e = c.ensemble;
  CLI::App* ens = app->add_subcommand(
      "ensemble", "run N realisations of a scene with consecutive seeds (under mpirun: ranks share the work queue)");
  ens->add_option("SCENE", e.scene, "the scene file (YAML)")->type_name("");
  ens->add_option("--realizations", raw.realizations, "number of realisations, 1 to 1e8 (required)")->type_name("N");
  ens->add_option("--seed-base", raw.seed_base, "seed of realisation 0 (default the scene's seed); k gets S + k")
      ->type_name("S");
  ens->add_option("--out", e.out, "output folder (default runs/<scene name>_ensemble, or _sweep with --grid)")
      ->type_name("DIR");
  add_set(ens, e.sets);
  one_each(ens->add_option("--set-realization", raw.set_realization,
                           "an override for realisation K only, e.g. 3:bonds[0].k=2; repeatable"))
      ->type_name("K:KEY.PATH=VALUE");
  ens->add_option("--jobs", raw.jobs, "realisations run at once per rank, 1 to 4096 (default cores / threads)")
      ->type_name("J");
  add_threads(ens, raw.threads, "OpenMP threads of each realisation, 1 to 1024 (default 1)");
  ens->add_option("--key", e.key, "the observables.csv column the statistics are taken over (default strain or time)")
      ->type_name("COLUMN");
  one_each(ens->add_option("--grid", raw.grid,
                           "a sweep: one ensemble per value, e.g. bonds[0].k=1,2,4; repeated, the product"))
      ->type_name("KEY.PATH=V1,V2,...");
  ens->add_flag_function("--no-plots", [&e](std::int64_t) { e.plots = false; }, "write the statistics but no plots");
  ens->add_flag("--quiet", e.quiet, "print only failures and the summary of failures");

  CLI::App* help = app->add_subcommand("help", "print the options of a command ('fracdem help run')");
  help->add_option("COMMAND", c.help_topic, "the command whose options to print")->type_name("");

  for (CLI::App* s : app->get_subcommands({})) s->allow_extras();
  app->allow_extras();
  return app;
}

std::string help_text(const std::string& sub) {
  CommandLine c;
  RawValues raw;
  auto app = make_app(c, raw);
  if (sub.empty()) return app->help();
  return app->get_subcommand(sub)->help("fracdem");
}

ParseOutcome parse_command_line(int argc, const char* const* argv, CommandLine& c) {
  RawValues raw;
  auto app = make_app(c, raw);
  ParseOutcome r;
  auto usage_error = [&](const std::string& msg) {
    r.exit_status = kExitUsage;
    r.err = "fracdem: error: " + msg + "\n";
  };
  std::string sub;
  try {
    app->parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    for (const CLI::App* s : app->get_subcommands()) sub = s->get_name();
    r.exit_status = kExitOk;
    r.out = help_text(sub);
    return r;
  } catch (const CLI::ParseError& e) {
    for (const CLI::App* s : app->get_subcommands()) sub = s->get_name();
    // An option of another subcommand is the first thing to say (check --restart X without SCENE).
    const auto extras = sub.empty() ? app->remaining() : app->get_subcommand(sub)->remaining();
    for (const auto& x : extras)
      if (x.size() > 1 && x[0] == '-') {
        usage_error(refuse_extras(*app, sub, extras));
        return r;
      }
    // CLI11's own words ("--out: 1 required DIR missing") in fracdem's, with the command they belong to.
    std::string what = e.what();
    std::smatch m;
    static const std::regex missing(R"(^(\S+): [0-9]+ required (\S+) missing)");
    if (std::regex_search(what, m, missing)) what = m[1].str() + " needs a value (" + m[2].str() + ")";
    usage_error(what + " (fracdem" + (sub.empty() ? "" : " " + sub) + "; 'fracdem help" +
                (sub.empty() ? "" : " " + sub) + "' lists its options)");
    return r;
  }
  for (const CLI::App* s : app->get_subcommands()) sub = s->get_name();
  c.command = sub;
  if (!app->remaining().empty()) {
    usage_error(refuse_extras(*app, "", app->remaining()));
    return r;
  }
  if (!sub.empty()) {
    const auto extras = app->get_subcommand(sub)->remaining();
    if (!extras.empty()) {
      usage_error(refuse_extras(*app, sub, extras));
      return r;
    }
  }
  if (c.version) {
    c.command = "version";
    r.exit_status = kExitOk;
    return r;
  }
  if (sub.empty()) {
    usage_error("missing command: one of run, check, plugins, ensemble, help\n" + app->help());
    return r;
  }
  if (sub == "help") {
    const auto names = subcommand_names();
    if (!c.help_topic.empty() && std::find(names.begin(), names.end(), c.help_topic) == names.end()) {
      usage_error("help " + c.help_topic + ": no such command; the commands are run, check, plugins, ensemble, help");
      return r;
    }
    r.exit_status = kExitOk;
    r.out = help_text(c.help_topic);
    return r;
  }
  if (const std::string err = check_values(*app, c, raw); !err.empty()) {
    usage_error(err + "; 'fracdem help " + sub + "' lists its options");
    return r;
  }
  return r;
}

}  // namespace fracdem::runner
