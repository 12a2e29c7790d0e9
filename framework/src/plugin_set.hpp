#pragma once
// Every plugin of a scene, created in the family table's order
// (fracdem/families.hpp), with typed views for the kernel parts that call one
// family. The set owns the plugin objects; the catalog that loaded their
// libraries must outlive it.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fracdem/families.hpp"
#include "fracdem/plugin.hpp"
#include "scene.hpp"

namespace fracdem {

class PluginSet {
 public:
  // Creates the plugin of every block; a plugin that does not implement its
  // family's base class, or refuses its parameters, is a BuildError at its block.
  explicit PluginSet(const Scene& scene);

  struct Instance {
    const Block* block;
    const FamilyInfo* family;
    std::unique_ptr<Plugin> plugin;
  };
  const std::vector<Instance>& all() const { return all_; }

  // True if some plugin needs rotational degrees of freedom; `who` lists them.
  bool need_rotations(std::string* who = nullptr) const;
  // The plugins a checkpoint carries, with the prefix of their sections ("bonds[0]/central_spring/").
  std::vector<std::pair<std::string, Plugin*>> checkpointed() const;

  Generator* generator = nullptr;
  std::vector<BondLaw*> bond_laws;
  std::vector<std::string> bond_names;  // per bond law: its plugin name
  std::vector<FractureLaw*> fracture;
  ContactLaw* contact = nullptr;
  std::vector<Wall*> walls;
  Integrator* integrator = nullptr;
  std::vector<Loading*> loadings;
  ForceField* damping = nullptr;
  std::vector<Output*> outputs;
  std::vector<Analysis*> analyses;

  // An analysis a program adds to its session (Session::add_analysis): owned
  // here, evaluated after the scene's analyses, never checkpointed.
  void add_analysis(std::unique_ptr<Analysis> a);

 private:
  std::vector<Instance> all_;
  std::vector<std::unique_ptr<Analysis>> added_;
};

}  // namespace fracdem
