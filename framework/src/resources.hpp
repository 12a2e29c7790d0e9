#pragma once
// Resource limits (docs/reliability.md): a scene that asks for more memory than
// the machine has is refused before its model is generated, with the
// estimate, instead of being killed for memory halfway through a run.

#include <string>

#include "fracdem/plugin.hpp"

namespace fracdem {

struct ModelFootprint {
  bool rotations = false, contacts = false;
};

// Bytes a model of that size takes while it runs (state, tables, the
// integrator's and broad phase's buffers, the generated copy while it is built).
double estimated_bytes(const Generator::Size& size, const ModelFootprint& f);

// Memory this process may still use: the smallest of FRACDEM_MEMORY_LIMIT
// (bytes, or with a K, M or G suffix), the cgroup's memory.max less what it
// uses, and MemAvailable of /proc/meminfo; `source` names the one that won.
// Negative when none is known.
double available_bytes(std::string& source);

// "" when a model of that size fits; otherwise the message refusing it.
std::string check_model_size(const Generator::Size& size, const ModelFootprint& f);

}  // namespace fracdem
