#include "plugin_catalog.hpp"

#include "fracdem/families.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "diagnostics.hpp"

namespace fs = std::filesystem;

namespace fracdem {

static std::vector<const PluginDescriptor*>& builtins() {
  static std::vector<const PluginDescriptor*> list;
  return list;
}

void register_builtin(const PluginDescriptor* d) { builtins().push_back(d); }

static const PluginDescriptor* find_builtin(const std::string& family, const std::string& name) {
  for (auto* d : builtins())
    if (family == d->family && name == d->name) return d;
  return nullptr;
}

std::vector<std::string> PluginCatalog::default_dirs() {
  std::vector<std::string> dirs;
  // The kernel library sits in <prefix>/lib (build or install); plugins in
  // <prefix>/lib/fracdem/plugins beside it.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&register_builtin), &info) && info.dli_fname) {
    fs::path lib = fs::weakly_canonical(fs::absolute(info.dli_fname)).parent_path();
    dirs.push_back((lib / "fracdem" / "plugins").string());
  }
  if (const char* env = std::getenv("FRACDEM_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  return dirs;
}

PluginCatalog::PluginCatalog(std::vector<std::string> dirs) : dirs_(std::move(dirs)) {}

// Libraries stay loaded for the whole run: plugin objects and their vtables
// live in them, and the catalog outlives every plugin object it made.
PluginCatalog::~PluginCatalog() {
  loaded_.clear();
  for (void* h : handles_) dlclose(h);
}

std::string PluginCatalog::file_name(const std::string& family, const std::string& name) {
  return "libfracdem_" + family + "_" + name + ".so";
}

const PluginInfo& PluginCatalog::get(const std::string& family, const std::string& name) {
  const std::string key = family + "/" + name;
  if (auto it = loaded_.find(key); it != loaded_.end()) return *it->second;

  std::vector<std::string> found;
  std::set<std::string> seen;
  for (auto& d : dirs_) {
    fs::path p = fs::path(d) / file_name(family, name);
    std::error_code ec;
    // A link that cannot be followed (a loop, a missing target) is there but
    // unusable: say so instead of "unknown plugin".
    if (fs::is_symlink(fs::symlink_status(p, ec)) && !fs::exists(fs::status(p, ec)))
      throw PluginError(p.string() + " is a symbolic link that cannot be followed (" +
                        (ec ? ec.message() : std::string("its target is missing")) + ")");
    if (fs::exists(p, ec)) {
      const std::string canon = fs::weakly_canonical(p, ec).string();
      if (seen.insert(canon).second) found.push_back(p.string());
    }
  }
  const PluginDescriptor* builtin = find_builtin(family, name);
  if (builtin && !found.empty())
    throw PluginError("duplicate " + family + " plugin '" + name + "': built into the kernel and also in " +
                      found[0]);
  if (found.size() > 1)
    throw PluginError("duplicate " + family + " plugin '" + name + "': found in " + found[0] + " and in " +
                      found[1] + "; remove one or take its folder off the plugin path");
  if (builtin) {
    auto info = std::make_unique<PluginInfo>();
    info->descriptor = builtin;
    info->library = "(built-in)";
    builtin->describe(info->schema);
    return *(loaded_[key] = std::move(info));
  }
  if (found.empty()) {
    const auto names = available(family);
    std::string msg = "unknown " + family + " plugin '" + name + "'";
    const std::string near = nearest_name(name, names);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    msg += names.empty() ? "; none are available" : "; available: " + join(names);
    msg += "; searched for " + file_name(family, name) + " in: " + (dirs_.empty() ? "(no folders)" : join(dirs_));
    throw PluginError(msg);
  }
  return load_file(found[0], family, name);
}

const PluginInfo& PluginCatalog::load_file(const std::string& path, const std::string& family,
                                           const std::string& name) {
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) throw PluginError("cannot load plugin library " + path + ": " + dlerror());
  using Entry = const PluginDescriptor* (*)();
  dlerror();
  auto entry = reinterpret_cast<Entry>(dlsym(h, FRACDEM_PLUGIN_ENTRY_NAME));
  if (!entry) {
    dlclose(h);
    throw PluginError(path + " is not a fracdem plugin: it exports no '" FRACDEM_PLUGIN_ENTRY_NAME
                      "' entry point (add one FRACDEM_PLUGIN(...) line to the plugin's source)");
  }
  const PluginDescriptor* d = entry();
  if (!d) {
    dlclose(h);
    throw PluginError(path + ": its entry point '" FRACDEM_PLUGIN_ENTRY_NAME
                      "' returned no descriptor (null); register the plugin with one FRACDEM_PLUGIN(...) line");
  }
  if (d->abi_version != kAbiVersion) {
    const int v = d->abi_version;
    dlclose(h);
    throw PluginError(path + " was built for kernel ABI version " + std::to_string(v) +
                      ", but this kernel has ABI version " + std::to_string(kAbiVersion) +
                      ": rebuild the plugin against this fracdem");
  }
  // A hand-written descriptor may leave fields null; each would crash later.
  const std::pair<const char*, bool> fields[] = {{"family", d->family != nullptr}, {"name", d->name != nullptr},
                                                 {"version", d->version != nullptr},
                                                 {"summary", d->summary != nullptr},
                                                 {"describe", d->describe != nullptr},
                                                 {"create", d->create != nullptr}};
  for (const auto& [field, set] : fields)
    if (!set) {
      dlclose(h);
      throw PluginError(path + ": its plugin descriptor has no '" + field +
                        "' (null); register the plugin with one FRACDEM_PLUGIN(...) line");
    }
  if (family != d->family || name != d->name) {
    const std::string declared = std::string(d->family) + "/" + d->name;
    dlclose(h);
    throw PluginError(path + " declares plugin '" + declared + "' but its file name promises '" + family +
                      "/" + name + "'; rename the file or fix its FRACDEM_PLUGIN line");
  }
  handles_.push_back(h);
  auto info = std::make_unique<PluginInfo>();
  info->descriptor = d;
  info->library = path;
  try {
    d->describe(info->schema);
  } catch (const std::exception& e) {
    throw PluginError(path + ": its describe() failed: " + e.what());
  } catch (...) {
    throw PluginError(path + ": its describe() threw something that is not a std::exception");
  }
  return *(loaded_[family + "/" + name] = std::move(info));
}

std::vector<std::string> PluginCatalog::available(const std::string& family) const {
  std::set<std::string> names;
  for (auto* d : builtins())
    if (family == d->family) names.insert(d->name);
  const std::string prefix = "libfracdem_" + family + "_";
  for (auto& d : dirs_) {
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      if (f.rfind(prefix, 0) == 0 && f.size() > prefix.size() + 3 && f.substr(f.size() - 3) == ".so")
        names.insert(f.substr(prefix.size(), f.size() - prefix.size() - 3));
    }
  }
  return {names.begin(), names.end()};
}

std::vector<const PluginInfo*> PluginCatalog::load_all(std::vector<std::string>& errors) {
  std::vector<const PluginInfo*> out;
  for (const FamilyInfo& f : families()) {
    const char* fam = f.name;
    for (auto& n : available(fam)) {
      try {
        out.push_back(&get(fam, n));
      } catch (const PluginError& e) {
        errors.push_back(e.what());
      }
    }
  }
  return out;
}

}  // namespace fracdem
