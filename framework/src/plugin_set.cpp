#include "plugin_set.hpp"

#include "build_error.hpp"

namespace fracdem {

namespace {

// Creates the plugin of a block and checks that it implements its family's base class.
std::unique_ptr<Plugin> create(const Block& b, const FamilyInfo& f) {
  Plugin* raw = nullptr;
  located(b, [&] { raw = b.plugin->descriptor->create(b.params); });
  if (!f.implements(raw)) {
    delete raw;
    fail(b, "", "plugin '" + b.type + "' from " + b.plugin->library + " does not implement the " + b.family +
                    " interface");
  }
  return std::unique_ptr<Plugin>(raw);
}

template <class T>
T* as(const std::unique_ptr<Plugin>& p) {
  return static_cast<T*>(p.get());  // create() checked the family's base class
}

}  // namespace

PluginSet::PluginSet(const Scene& scene) {
  for (const FamilyInfo& f : families())
    for (const Block& b : scene.of(f.id)) all_.push_back({&b, &f, create(b, f)});
  for (const auto& e : all_) {
    switch (e.family->id) {
      case FamilyId::generator: generator = as<Generator>(e.plugin); break;
      case FamilyId::bond:
        bond_laws.push_back(as<BondLaw>(e.plugin));
        bond_names.push_back(e.block->type);
        break;
      case FamilyId::fracture: fracture.push_back(as<FractureLaw>(e.plugin)); break;
      case FamilyId::contact:
        if (contact)
          fail(*e.block, "", "one contact law per scene for now; " + scene.contacts()[0].path + " is already there");
        contact = as<ContactLaw>(e.plugin);
        break;
      case FamilyId::wall: walls.push_back(as<Wall>(e.plugin)); break;
      case FamilyId::integrator: integrator = as<Integrator>(e.plugin); break;
      case FamilyId::loading: loadings.push_back(as<Loading>(e.plugin)); break;
      case FamilyId::damping: damping = as<ForceField>(e.plugin); break;
      case FamilyId::output: outputs.push_back(as<Output>(e.plugin)); break;
      case FamilyId::analysis: analyses.push_back(as<Analysis>(e.plugin)); break;
    }
  }
}

bool PluginSet::need_rotations(std::string* who) const {
  bool any = false;
  for (const auto& e : all_) {
    if (!e.plugin->needs().rotations) continue;
    any = true;
    if (who) *who += (who->empty() ? "" : ", ") + e.block->path + " (" + e.block->type + ")";
  }
  return any;
}

std::vector<std::pair<std::string, Plugin*>> PluginSet::checkpointed() const {
  std::vector<std::pair<std::string, Plugin*>> out;
  for (const auto& e : all_)
    if (e.family->checkpointed) out.emplace_back(e.block->path + "/" + e.block->type + "/", e.plugin.get());
  return out;
}

void PluginSet::add_analysis(std::unique_ptr<Analysis> a) {
  analyses.push_back(a.get());
  added_.push_back(std::move(a));
}

}  // namespace fracdem
