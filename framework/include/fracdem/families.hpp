#pragma once
// The plugin families, each described once. The scene loader, the resolved
// scene, `--dry-run`, `run.json`, checkpoints, the plugin catalog, the
// parameter reference and the reference tests all walk this table; adding a
// family is one enumerator, one row and its base class (docs/architecture.md
// "The family table").

#include <array>
#include <cstddef>
#include <string_view>

namespace fracdem {

class Plugin;

// The order of the enumerators is the order of the table, which is the order
// of the blocks in the resolved scene (scene.resolved.yaml), in `run.json`, in
// checkpoints and in `fracdem plugins`.
enum class FamilyId : std::size_t {
  generator,
  bond,
  fracture,
  contact,
  wall,
  integrator,
  loading,
  damping,
  output,
  analysis,
};
inline constexpr std::size_t kFamilyCount = 10;

// How many blocks of a family a scene may have, and how they are written.
enum class Multiplicity {
  exactly_one,  // one block (model, integrator): missing is an error
  at_most_one,  // one block or none (damping)
  list,         // a list of blocks, possibly empty (bonds, loading, ...)
};

// What the reference tests record of a family's plugins (tests/reference):
// the dynamics they drive, the model they generate, or the files they write.
enum class Produces { dynamics, model, files };

struct FamilyInfo {
  FamilyId id;
  const char* name;       // PluginDescriptor::family and the library prefix libfracdem_<name>_*
  const char* scene_key;  // where the blocks go in a scene file
  Multiplicity count;
  const char* title;      // the family in words ("bond law"), for the reference pages
  const char* base;       // the C++ base class a plugin of the family derives from
  const char* stage;      // the stage of Wittel et al. Table 1 it runs in, for the docs and --dry-run
  // The scene's block when it has to be there and is not: the hint of the error.
  const char* missing_hint;
  bool checkpointed;      // its instances save their state into checkpoints
  bool in_run_json;       // listed in run.json's "plugins"
  // A list family without blocks is still written, as [], in the resolved
  // scene (bonds: [] says the particles are loose); false: left out.
  bool listed_when_empty;
  Produces produces;
  // True if the plugin object implements this family's base class (the
  // loader refuses a library whose object does not).
  bool (*implements)(const Plugin*);
};

// The table, in FamilyId order.
const std::array<FamilyInfo, kFamilyCount>& families();
inline const FamilyInfo& family_info(FamilyId id) { return families()[static_cast<std::size_t>(id)]; }
// The row of a family name ("bond"), or nullptr.
const FamilyInfo* find_family(std::string_view name);

}  // namespace fracdem
