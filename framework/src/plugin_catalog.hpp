#pragma once
// Finds plugin libraries by name on the search path, loads only those asked
// for, and checks each one's entry point and ABI stamp. Every failure is a hard
// error naming the file (both files for a duplicate name): a plugin that fails
// to load never turns into a later "unknown type" (the OpenFOAM pain, STYLE.md).

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace fracdem {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PluginInfo {
  const PluginDescriptor* descriptor = nullptr;
  std::string library;  // file it came from, or "(built-in)"
  Schema schema;
  std::string family() const { return descriptor->family; }
  std::string name() const { return descriptor->name; }
};

// Plugins compiled into the kernel (loadings, damping) register here.
void register_builtin(const PluginDescriptor* d);

class PluginCatalog {
 public:
  // The build's (or installation's) plugin folder, then FRACDEM_PLUGIN_PATH.
  static std::vector<std::string> default_dirs();
  explicit PluginCatalog(std::vector<std::string> dirs = default_dirs());
  ~PluginCatalog();
  PluginCatalog(const PluginCatalog&) = delete;
  PluginCatalog& operator=(const PluginCatalog&) = delete;

  void append_dir(const std::string& dir) { dirs_.push_back(dir); }
  const std::vector<std::string>& dirs() const { return dirs_; }

  // Loads (once) and returns family/name; throws PluginError.
  const PluginInfo& get(const std::string& family, const std::string& name);
  // Names available in a family (built-ins and files on the path), sorted, unloaded.
  std::vector<std::string> available(const std::string& family) const;
  // Loads every plugin on the path; failures are returned, not thrown.
  std::vector<const PluginInfo*> load_all(std::vector<std::string>& errors);
  // The file name a plugin must have: libfracdem_<family>_<name>.so
  static std::string file_name(const std::string& family, const std::string& name);

 private:
  const PluginInfo& load_file(const std::string& path, const std::string& family, const std::string& name);
  std::vector<std::string> dirs_;
  std::map<std::string, std::unique_ptr<PluginInfo>> loaded_;  // "family/name"
  std::vector<void*> handles_;
};

}  // namespace fracdem
