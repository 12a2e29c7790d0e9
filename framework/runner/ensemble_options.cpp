#include "ensemble_options.hpp"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

#include "ensemble.hpp"

namespace fracdem::runner {

const char* const kEnsembleUsage =
    "  fracdem ensemble SCENE --realizations N [--seed-base S] [--out DIR] [--set key.path=value]...\n"
    "                   [--set-realization K:key.path=value]... [--jobs J] [--threads T] [--key COLUMN]\n"
    "                   [--grid key.path=v1,v2,...]... [--no-plots] [--quiet]\n"
    "  mpirun -np R fracdem ensemble SCENE --realizations N ...   (ranks share the work queue)\n";

namespace {

std::optional<long long> whole(const std::string& v, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end || errno || x < lo || x > hi) return std::nullopt;
  return x;
}

}  // namespace

bool parse_ensemble_options(int argc, char** argv, EnsembleOptions& o, std::string& err) {
  for (int k = 2; k < argc; ++k) {
    const std::string s = argv[k];
    auto value = [&](const char* name) -> std::optional<std::string> {
      const std::string eq = std::string(name) + "=";
      if (s.rfind(eq, 0) == 0) return s.substr(eq.size());
      if (s != name) return std::nullopt;
      if (k + 1 >= argc) throw std::runtime_error(std::string(name) + " needs a value");
      return std::string(argv[++k]);
    };
    try {
      if (auto v = value("--realizations")) {
        auto n = whole(*v, 1, 100000000);
        if (!n) { err = "--realizations expects a whole number from 1 to 1e8, found '" + *v + "'"; return false; }
        o.realizations = *n;
      } else if (auto v = value("--seed-base")) {
        char* end = nullptr;
        errno = 0;
        const unsigned long long sd = std::strtoull(v->c_str(), &end, 10);
        if (v->empty() || *end || errno || (*v)[0] == '-') {
          err = "--seed-base expects a whole number >= 0, found '" + *v + "'";
          return false;
        }
        o.seed_base = sd;
      } else if (auto v = value("--out")) o.out = *v;
      else if (auto v = value("--key")) o.key = *v;
      else if (auto v = value("--set")) o.sets.push_back(*v);
      else if (auto v = value("--grid")) {
        GridAxis axis;
        if (!parse_grid_axis(*v, axis, err)) return false;
        o.grid.push_back(std::move(axis));
      }
      else if (auto v = value("--set-realization")) {
        const auto colon = v->find(':');
        auto idx = colon == std::string::npos ? std::nullopt : whole(v->substr(0, colon), 0, 100000000);
        if (!idx || colon + 1 >= v->size()) {
          err = "--set-realization expects K:key.path=value (K the realisation's index), found '" + *v + "'";
          return false;
        }
        o.realization_sets[static_cast<long>(*idx)].push_back(v->substr(colon + 1));
      } else if (auto v = value("--jobs")) {
        auto j = whole(*v, 1, 4096);
        if (!j) { err = "--jobs expects a whole number from 1 to 4096, found '" + *v + "'"; return false; }
        o.jobs = static_cast<int>(*j);
      } else if (auto v = value("--threads")) {
        auto t = whole(*v, 1, 1024);
        if (!t) { err = "--threads expects a whole number from 1 to 1024, found '" + *v + "'"; return false; }
        o.threads = static_cast<int>(*t);
      } else if (s == "--no-plots") o.plots = false;
      else if (s == "--quiet") o.quiet = true;
      else if (s == "--help" || s == "-h") o.help = true;
      else if (!s.empty() && s[0] == '-') { err = "unknown option '" + s + "'"; return false; }
      else if (o.scene.empty()) o.scene = s;
      else { err = "unexpected argument '" + s + "'"; return false; }
    } catch (const std::exception& e) {
      err = e.what();
      return false;
    }
  }
  if (o.help) return true;
  if (o.scene.empty()) { err = "missing SCENE"; return false; }
  if (o.realizations < 0) { err = "missing --realizations N"; return false; }
  for (const auto& [k, _] : o.realization_sets)
    if (k >= o.realizations) {
      err = "--set-realization " + std::to_string(k) + ":… names no realisation (indices run from 0 to " +
            std::to_string(o.realizations - 1) + ")";
      return false;
    }
  return true;
}

// One realisation: where it runs, with which seed and overrides, and how it went.

}  // namespace fracdem::runner
