// The plugin loader's failure modes, each a hard PluginError naming the file(s):
// no entry point, wrong ABI stamp, the same name in two folders (or also built
// in), a name found nowhere, a declared name that differs from the file name,
// and a file that is no shared object. Fixture libraries are built by
// tests/input/CMakeLists.txt into FIXTURE_DIR_A and FIXTURE_DIR_B.

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "plugin_catalog.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace fs = std::filesystem;
using namespace fracdem;

namespace {

const std::string kDirA = FIXTURE_DIR_A;
const std::string kDirB = FIXTURE_DIR_B;
std::string lib(const std::string& dir, const std::string& name) { return dir + "/libfracdem_bond_" + name + ".so"; }

// The PluginError text of catalog.get(family, name), or "" when it loads.
std::string get_error(PluginCatalog& catalog, const std::string& family, const std::string& name) {
  try {
    catalog.get(family, name);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// A fresh folder for files written at test time (kept out of the fixture folders,
// whose listing other tests assert).
fs::path scratch_dir(const std::string& tag) {
  const fs::path d = fs::path(::testing::TempDir()) / ("fracdem_loader_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

}  // namespace

TEST(InputPluginLoader, FixturesWereBuilt) {
  for (auto& f : {lib(kDirA, "twin"), lib(kDirB, "twin"), lib(kDirA, "noentry"), lib(kDirA, "badabi"),
                  lib(kDirA, "misnamed")})
    EXPECT_TRUE(fs::exists(f)) << f;
}

TEST(InputPluginLoader, ValidPluginLoadsFromEitherFolder) {
  PluginCatalog a({kDirA});
  const PluginInfo& pa = a.get("bond", "twin");
  EXPECT_EQ(pa.library, lib(kDirA, "twin"));
  EXPECT_STREQ(pa.descriptor->version, "1.0.0-a");
  EXPECT_EQ(pa.descriptor->abi_version, kAbiVersion);
  EXPECT_EQ(pa.family(), "bond");
  EXPECT_EQ(pa.name(), "twin");
  ASSERT_NE(pa.schema.find("k"), nullptr);
  EXPECT_TRUE(pa.schema.find("k")->required);
  EXPECT_EQ(&a.get("bond", "twin"), &pa);  // loaded once

  PluginCatalog b({kDirB});
  const PluginInfo& pb = b.get("bond", "twin");
  EXPECT_EQ(pb.library, lib(kDirB, "twin"));
  EXPECT_STREQ(pb.descriptor->version, "1.0.0-b");
}

TEST(InputPluginLoader, SameFolderTwiceIsNoDuplicate) {
  PluginCatalog c({kDirA, kDirA + "/.", kDirA + "/../a"});
  EXPECT_EQ(get_error(c, "bond", "twin"), "");
}

TEST(InputPluginLoader, MissingEntryPoint) {
  PluginCatalog c({kDirA});
  EXPECT_EQ(get_error(c, "bond", "noentry"),
            lib(kDirA, "noentry") +
                " is not a fracdem plugin: it exports no 'fracdem_plugin_entry' entry point (add one "
                "FRACDEM_PLUGIN(...) line to the plugin's source)");
}

TEST(InputPluginLoader, WrongAbiVersion) {
  PluginCatalog c({kDirA});
  const std::string expected = lib(kDirA, "badabi") + " was built for kernel ABI version " +
                               std::to_string(kAbiVersion + 1) + ", but this kernel has ABI version " +
                               std::to_string(kAbiVersion) + ": rebuild the plugin against this fracdem";
  EXPECT_EQ(get_error(c, "bond", "badabi"), expected);
  // A failure is not remembered as a success (nor turned into "unknown plugin").
  EXPECT_EQ(get_error(c, "bond", "badabi"), expected);
}

// Broken registrations are errors naming the library, never a crash.
TEST(InputPluginLoader, NullDescriptorOrFieldsAreRefused) {
  const std::string dir = FIXTURE_DIR_E;
  PluginCatalog c({dir});
  EXPECT_EQ(get_error(c, "bond", "nulldesc"),
            lib(dir, "nulldesc") + ": its entry point 'fracdem_plugin_entry' returned no descriptor (null); register "
                                   "the plugin with one FRACDEM_PLUGIN(...) line");
  EXPECT_EQ(get_error(c, "bond", "nullfields"),
            lib(dir, "nullfields") + ": its plugin descriptor has no 'summary' (null); register the plugin with one "
                                     "FRACDEM_PLUGIN(...) line");
  EXPECT_EQ(get_error(c, "bond", "describethrows"),
            lib(dir, "describethrows") + ": its describe() failed: the schema is not ready");
}

TEST(InputPluginLoader, ConstructorThrowingANonStdExceptionIsAnError) {
  const std::string dir = FIXTURE_DIR_E;
  const std::string scene = "fracdem: 1\nplugin_path: " + dir +
                            "\nmodel: {type: triangular_lattice, nx: 6, ny: 4, spacing: 1.0, fibre_fraction: 0.6, density: 1.0}\n"
                            "bonds: [{type: createthrows}]\n"
                            "integrator: {type: velocity_verlet, dt: 0.1}\nstop: {max_steps: 10}\n";
  PluginCatalog c;
  Diagnostics diag;
  const Scene s = load_scene_text(scene, "thrower.yaml", {}, c, diag);
  ASSERT_TRUE(diag.empty()) << diag.format();
  try {
    Simulation sim(s, c);
    FAIL() << "a plugin constructor that throws must fail the build";
  } catch (const BuildError& e) {
    EXPECT_EQ(std::string(e.what()),
              "thrower.yaml:4:9: error: bonds[0]: plugin 'createthrows' from " + lib(dir, "createthrows") +
                  " threw something that is not a std::exception; plugins must throw std::exception "
                  "(std::runtime_error with a message)");
  }
}

TEST(InputPluginLoader, ASymlinkLoopIsNamedAsOne) {
  const fs::path d = scratch_dir("loop");
  fs::create_symlink("libfracdem_bond_loop.so", d / "libfracdem_bond_loop.so");
  PluginCatalog c({d.string()});
  EXPECT_EQ(get_error(c, "bond", "loop"), (d / "libfracdem_bond_loop.so").string() +
                                              " is a symbolic link that cannot be followed (Too many levels of "
                                              "symbolic links)");
}

TEST(InputPluginLoader, DuplicateNamesBothFiles) {
  PluginCatalog c({kDirA, kDirB});
  EXPECT_EQ(get_error(c, "bond", "twin"), "duplicate bond plugin 'twin': found in " + lib(kDirA, "twin") +
                                              " and in " + lib(kDirB, "twin") +
                                              "; remove one or take its folder off the plugin path");
  PluginCatalog r({kDirB, kDirA});  // in search order
  EXPECT_EQ(get_error(r, "bond", "twin"), "duplicate bond plugin 'twin': found in " + lib(kDirB, "twin") +
                                              " and in " + lib(kDirA, "twin") +
                                              "; remove one or take its folder off the plugin path");
}

TEST(InputPluginLoader, DuplicateOfABuiltIn) {
  // The check comes before loading, so the file's content does not matter.
  const fs::path d = scratch_dir("builtin_dup");
  const fs::path f = d / PluginCatalog::file_name("loading", "velocity");
  write_bytes(f, "placeholder");
  PluginCatalog c({d.string()});
  EXPECT_EQ(get_error(c, "loading", "velocity"),
            "duplicate loading plugin 'velocity': built into the kernel and also in " + f.string());
  fs::remove_all(d);
}

TEST(InputPluginLoader, UnknownNameListsFoldersAndNearest) {
  PluginCatalog c({kDirA, kDirB});
  EXPECT_EQ(get_error(c, "bond", "twim"),
            "unknown bond plugin 'twim' (did you mean 'twin'?); available: badabi, misnamed, noentry, twin; "
            "searched for libfracdem_bond_twim.so in: " +
                kDirA + ", " + kDirB);
  // Nothing close: no suggestion.
  EXPECT_EQ(get_error(c, "bond", "beam_timoshenko"),
            "unknown bond plugin 'beam_timoshenko'; available: badabi, misnamed, noentry, twin; "
            "searched for libfracdem_bond_beam_timoshenko.so in: " +
                kDirA + ", " + kDirB);
  PluginCatalog none(std::vector<std::string>{});
  EXPECT_EQ(get_error(none, "bond", "twin"),
            "unknown bond plugin 'twin'; none are available; searched for libfracdem_bond_twin.so in: (no folders)");
}

TEST(InputPluginLoader, DeclaredNameDiffersFromFileName) {
  PluginCatalog c({kDirA});
  EXPECT_EQ(get_error(c, "bond", "misnamed"),
            lib(kDirA, "misnamed") +
                " declares plugin 'bond/other_name' but its file name promises 'bond/misnamed'; rename the file or "
                "fix its FRACDEM_PLUGIN line");
}

TEST(InputPluginLoader, NotASharedObject) {
  const fs::path d = scratch_dir("garbage");
  const fs::path f = d / PluginCatalog::file_name("bond", "garbage");
  write_bytes(f, std::string("this is not an ELF shared object, only text pretending to be one....\n") +
                     std::string(64, '\x7f') + std::string("\0\1\2\3", 4));
  // What the dynamic loader itself says about this file.
  dlerror();
  void* h = dlopen(f.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_EQ(h, nullptr);
  const std::string why = dlerror();
  ASSERT_NE(why.find(f.string()), std::string::npos) << why;

  PluginCatalog c({d.string()});
  EXPECT_EQ(get_error(c, "bond", "garbage"), "cannot load plugin library " + f.string() + ": " + why);
  fs::remove_all(d);
}

TEST(InputPluginLoader, AvailableListsFilesAndBuiltIns) {
  PluginCatalog c({kDirA, kDirB});
  EXPECT_EQ(c.available("bond"), (std::vector<std::string>{"badabi", "misnamed", "noentry", "twin"}));
  EXPECT_TRUE(c.available("fracture").empty());
  const auto loading = c.available("loading");  // built into the kernel
  EXPECT_TRUE(contains(loading, "velocity"));
  EXPECT_TRUE(contains(loading, "displacement"));
  EXPECT_TRUE(contains(c.available("damping"), "viscous"));
}

TEST(InputPluginLoader, LoadAllReturnsEveryFailure) {
  PluginCatalog c({kDirA});
  std::vector<std::string> errors;
  const auto loaded = c.load_all(errors);
  ASSERT_EQ(errors.size(), 3u);  // noentry, badabi, misnamed; twin loads
  auto has_error_for = [&](const std::string& file) {
    return std::any_of(errors.begin(), errors.end(), [&](const std::string& e) { return e.rfind(file, 0) == 0; });
  };
  EXPECT_TRUE(has_error_for(lib(kDirA, "noentry")));
  EXPECT_TRUE(has_error_for(lib(kDirA, "badabi")));
  EXPECT_TRUE(has_error_for(lib(kDirA, "misnamed")));
  EXPECT_TRUE(std::any_of(loaded.begin(), loaded.end(), [](const PluginInfo* p) {
    return p->name() == "twin" && p->library == lib(kDirA, "twin");
  }));
  EXPECT_TRUE(std::any_of(loaded.begin(), loaded.end(), [](const PluginInfo* p) {
    return p->name() == "velocity" && p->library == "(built-in)";
  }));
}

TEST(InputPluginLoader, DefaultDirsFindTheBuildsPlugins) {
  PluginCatalog c;
  ASSERT_FALSE(c.dirs().empty());
  EXPECT_EQ(fs::path(c.dirs()[0]).lexically_normal(),
            (fs::path(FRACDEM_BINARY_DIR) / "lib" / "fracdem" / "plugins").lexically_normal());
  EXPECT_TRUE(contains(c.available("bond"), "central_spring"));
  EXPECT_TRUE(contains(c.available("loading"), "velocity"));
  EXPECT_TRUE(contains(c.available("generator"), "triangular_lattice"));
  EXPECT_TRUE(contains(c.available("integrator"), "velocity_verlet"));
  EXPECT_FALSE(contains(c.available("bond"), "twin"));  // fixtures stay out of the build's folder
  const PluginInfo& cs = c.get("bond", "central_spring");
  EXPECT_EQ(cs.library, c.dirs()[0] + "/libfracdem_bond_central_spring.so");
  EXPECT_EQ(cs.descriptor->abi_version, kAbiVersion);
}

// A scene's plugin_path reaches the loader, relative to the scene's folder, and a
// loader failure is reported at the block's type, not as "unknown plugin".
TEST(InputPluginLoader, SceneReportsLoaderFailuresAtTheType) {
  const std::string scene_name = std::string(FIXTURE_ROOT) + "/virtual_scene.yaml";  // never read: text below
  auto scene_with = [](const std::string& plugin_path, const std::string& bond) {
    return "fracdem: 1\n"
           "plugin_path: " + plugin_path + "\n"
           "model: {type: triangular_lattice, nx: 6, ny: 4, spacing: 1.0, fibre_fraction: 0.6, density: 1.9245}\n"
           "bonds:\n"
           "  - type: " + bond + "\n"
           "    k: 1.0\n"
           "integrator: {type: velocity_verlet, dt: 0.1}\n"
           "stop: {max_steps: 10}\n";
  };
  {
    PluginCatalog c;
    Diagnostics diag;
    load_scene_text(scene_with("a", "twin"), scene_name, {}, c, diag);
    EXPECT_TRUE(diag.empty()) << diag.format();
  }
  {
    PluginCatalog c;
    Diagnostics diag;
    load_scene_text(scene_with("a", "badabi"), scene_name, {}, c, diag);
    EXPECT_EQ(diag.format(), scene_name + ":5:11: error: bonds[0].type: " + lib(kDirA, "badabi") +
                                 " was built for kernel ABI version " + std::to_string(kAbiVersion + 1) +
                                 ", but this kernel has ABI version " + std::to_string(kAbiVersion) +
                                 ": rebuild the plugin against this fracdem\n");
  }
  {
    PluginCatalog c;
    Diagnostics diag;
    load_scene_text(scene_with("[a, b]", "twin"), scene_name, {}, c, diag);
    EXPECT_EQ(diag.format(), scene_name + ":5:11: error: bonds[0].type: duplicate bond plugin 'twin': found in " +
                                 lib(kDirA, "twin") + " and in " + lib(kDirB, "twin") +
                                 "; remove one or take its folder off the plugin path\n");
  }
}

// A scene whose bond law needs rotations with an integrator that has none is
// refused before any step, naming both plugins.
TEST(InputPluginLoader, BeamWithATranslationOnlyIntegratorIsRefused) {
  const std::string scene_name = std::string(FIXTURE_ROOT) + "/virtual_scene.yaml";  // never read
  const std::string text =
      "fracdem: 1\n"
      "plugin_path: a\n"
      "model: {type: square_lattice, nx: 3, ny: 1, spacing: 1.0, density: 1.0}\n"
      "bonds: [{type: timoshenko_beam, E: 1.0, width: 0.1}]\n"
      "integrator: {type: translation_only, dt: 0.1}\n"
      "stop: {max_steps: 10}\n";
  PluginCatalog c;
  Diagnostics diag;
  Scene scene = load_scene_text(text, scene_name, {}, c, diag);
  ASSERT_TRUE(diag.empty()) << diag.format();
  try {
    Simulation sim(scene, c);
    FAIL() << "the pair must be refused";
  } catch (const BuildError& e) {
    EXPECT_EQ(std::string(e.what()), scene_name +
                                         ":5:13: error: integrator.type: integrator 'translation_only' has no "
                                         "rotational degrees of freedom, but bonds[0] (timoshenko_beam) needs them");
  }
}
