#pragma once
// One stage of the step pipeline (Wittel et al. Table 1), for the list the pipeline
// runs, --dry-run prints and --profile times.

#include <functional>
#include <string>

namespace fracdem {

struct Block;

struct Stage {
  std::string name;    // Table 1 stage, e.g. "III forces"
  std::string detail;  // plugin and library behind it
  std::function<void()> run;  // empty for the stages a driver runs between steps (VI, VII)
  double seconds = 0;
};

// "central_spring (lib/…/libfracdem_bond_central_spring.so)", or "viscous (built-in)".
std::string plugin_label(const Block& b);

}  // namespace fracdem
