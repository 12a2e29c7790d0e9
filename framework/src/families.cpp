#include "fracdem/families.hpp"

#include "fracdem/plugin.hpp"

namespace fracdem {

namespace {

template <class Base>
bool is_a(const Plugin* p) {
  return dynamic_cast<const Base*>(p) != nullptr;
}

constexpr std::array<FamilyInfo, kFamilyCount> kTable = {{
    {.id = FamilyId::generator,
     .name = family::generator,
     .scene_key = "model",
     .count = Multiplicity::exactly_one,
     .title = "generator (model)",
     .base = "Generator",
     .stage = "I generate",
     .missing_hint = "missing 'model': expected a generator block such as {type: triangular_lattice, ...}",
     .checkpointed = false,
     .in_run_json = true,
     .listed_when_empty = false,
     .produces = Produces::model,
     .implements = is_a<Generator>},
    {.id = FamilyId::bond,
     .name = family::bond,
     .scene_key = "bonds",
     .count = Multiplicity::list,
     .title = "bond law",
     .base = "BondLaw",
     .stage = "III forces (V bond history)",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = true,
     .produces = Produces::dynamics,
     .implements = is_a<BondLaw>},
    {.id = FamilyId::fracture,
     .name = family::fracture,
     .scene_key = "fracture",
     .count = Multiplicity::list,
     .title = "fracture law",
     .base = "FractureLaw",
     .stage = "V fracture criterion",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = true,
     .produces = Produces::dynamics,
     .implements = is_a<FractureLaw>},
    {.id = FamilyId::contact,
     .name = family::contact,
     .scene_key = "contacts",
     .count = Multiplicity::list,
     .title = "contact law",
     .base = "ContactLaw",
     .stage = "III forces (pairs from II.5 neighbors)",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = true,
     .produces = Produces::dynamics,
     .implements = is_a<ContactLaw>},
    {.id = FamilyId::wall,
     .name = family::wall,
     .scene_key = "walls",
     .count = Multiplicity::list,
     .title = "wall",
     .base = "Wall",
     .stage = "III forces",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = false,
     .produces = Produces::dynamics,
     .implements = is_a<Wall>},
    {.id = FamilyId::integrator,
     .name = family::integrator,
     .scene_key = "integrator",
     .count = Multiplicity::exactly_one,
     .title = "integrator",
     .base = "Integrator",
     .stage = "II predictor, IV corrector",
     .missing_hint = "missing 'integrator': expected a block such as {type: velocity_verlet, dt: 0.05}",
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = false,
     .produces = Produces::dynamics,
     .implements = is_a<Integrator>},
    {.id = FamilyId::loading,
     .name = family::loading,
     .scene_key = "loading",
     .count = Multiplicity::list,
     .title = "loading",
     .base = "Loading",
     .stage = "II.4 boundary conditions, III forces",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = true,
     .produces = Produces::dynamics,
     .implements = is_a<Loading>},
    {.id = FamilyId::damping,
     .name = family::damping,
     .scene_key = "damping",
     .count = Multiplicity::at_most_one,
     .title = "damping",
     .base = "ForceField",
     .stage = "III forces",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = false,
     .produces = Produces::dynamics,
     .implements = is_a<ForceField>},
    {.id = FamilyId::output,
     .name = family::output,
     .scene_key = "output",
     .count = Multiplicity::list,
     .title = "output",
     .base = "Output",
     .stage = "VII observe",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = true,
     .produces = Produces::files,
     .implements = is_a<Output>},
    {.id = FamilyId::analysis,
     .name = family::analysis,
     .scene_key = "analyses",
     .count = Multiplicity::list,
     .title = "analysis",
     .base = "Analysis",
     .stage = "VII observe",
     .missing_hint = nullptr,
     .checkpointed = true,
     .in_run_json = true,
     .listed_when_empty = false,
     .produces = Produces::dynamics,
     .implements = is_a<Analysis>},
}};

constexpr bool rows_in_order() {
  for (std::size_t k = 0; k < kTable.size(); ++k)
    if (static_cast<std::size_t>(kTable[k].id) != k) return false;
  return true;
}
static_assert(rows_in_order(), "the family table's rows must follow FamilyId");

}  // namespace

const std::array<FamilyInfo, kFamilyCount>& families() { return kTable; }

const FamilyInfo* find_family(std::string_view name) {
  for (const auto& f : kTable)
    if (name == f.name) return &f;
  return nullptr;
}

}  // namespace fracdem
