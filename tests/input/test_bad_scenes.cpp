// Input validation: every file in tests/input/bad_scenes/ is a small valid
// scene (tests/input/scenes/valid_small.yaml) with one defect (or, for
// many_errors.yaml, eight). Each starts with comment lines
//   # expect: <substring of diag.format()>   (one or more, in the order reported)
//   # errors: <exact number of errors>
// and the loader must report exactly that. Also: bad --set overrides, the
// runner's exit status and messages, and the round trip of a resolved scene.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene.hpp"

namespace fs = std::filesystem;
using namespace fracdem;

namespace {

const fs::path kInputDir = fs::path(FRACDEM_SOURCE_DIR) / "tests" / "input";
const fs::path kBadDir = kInputDir / "bad_scenes";
const fs::path kValidSmall = kInputDir / "scenes" / "valid_small.yaml";
const fs::path kLatticeTension = fs::path(FRACDEM_SOURCE_DIR) / "scenes" / "lattice_tension.yaml";
const std::string kRunner = std::string(FRACDEM_BINARY_DIR) + "/bin/fracdem";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count_lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

struct Expectations {
  std::vector<std::string> parts;  // "# expect:" lines, in order
  long errors = -1;                // "# errors:"
};

// Reads the leading comment block; @PLUGIN_DIRS@ stands for the default plugin folders.
Expectations read_expectations(const fs::path& file) {
  Expectations e;
  std::ifstream in(file);
  std::string line;
  const std::string dirs = join(PluginCatalog::default_dirs());
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    if (line.rfind("# expect: ", 0) == 0) {
      std::string part = line.substr(10);
      for (std::size_t at; (at = part.find("@PLUGIN_DIRS@")) != std::string::npos;) part.replace(at, 13, dirs);
      e.parts.push_back(part);
    } else if (line.rfind("# errors: ", 0) == 0) {
      e.errors = std::stol(line.substr(10));
    }
  }
  return e;
}

std::vector<std::string> bad_scene_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(kBadDir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Checks that `parts` occur in `text` in this order (a part may sit on the
// same line as the one before it); returns what is missing.
std::string missing_in_order(const std::string& text, const std::vector<std::string>& parts) {
  std::string missing;
  std::size_t pos = 0;
  for (auto& p : parts) {
    const std::size_t at = text.find(p, pos);
    if (at == std::string::npos) {
      missing += "  not found (in order): " + p + "\n";
      if (text.find(p) != std::string::npos) missing += "    (it is there, but out of order)\n";
    } else {
      pos = at;
    }
  }
  return missing;
}

struct Loaded {
  Scene scene;
  Diagnostics diag;
};

Loaded load_file(const fs::path& file, const SceneOptions& opts = {}) {
  PluginCatalog catalog;
  Loaded l;
  l.scene = load_scene(file.string(), opts, catalog, l.diag);
  return l;
}

struct Proc {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string out, err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs the fracdem runner with `args` (already quoted), capturing both streams.
Proc run_fracdem(const std::string& args) {
  static int counter = 0;
  const fs::path base = fs::path(::testing::TempDir()) /
                        ("fracdem_input_runner_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const std::string cmd = quote(kRunner) + " " + args + " >" + quote(out) + " 2>" + quote(err);
  const int rc = std::system(cmd.c_str());
  Proc p;
  p.status = (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : -1;
  p.out = read_text(out);
  p.err = read_text(err);
  fs::remove(out);
  fs::remove(err);
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------
// The folder itself.

TEST(InputBadSceneFolder, HoldsEveryRequiredCase) {
  const auto names = bad_scene_names();
  for (const char* required :
       {"unknown_key", "wrong_type", "negative_dt", "fibre_fraction_too_high", "unknown_plugin", "missing_k_or_E",
        "missing_density", "malformed_yaml", "duplicate_key", "unknown_top_key", "bad_weibull", "many_errors",
        "tab_indent", "second_document", "deep_nesting"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required << ".yaml is missing";
}

TEST(InputBadSceneFolder, BaseSceneIsValid) {
  auto l = load_file(kValidSmall);
  EXPECT_TRUE(l.diag.empty()) << l.diag.format();
}

TEST(InputBadSceneFolder, ManyErrorsReportsAllEightTogether) {
  const fs::path f = kBadDir / "many_errors.yaml";
  ASSERT_EQ(read_expectations(f).errors, 8);
  auto l = load_file(f);
  ASSERT_EQ(l.diag.size(), 8u) << l.diag.format();
  // One line each, at eight different places of the file, all in this file.
  std::vector<int> lines;
  for (auto& d : l.diag.items()) {
    EXPECT_EQ(d.where.file, f.string());
    lines.push_back(d.where.line);
  }
  // The blocks come in the family table's order, which is this file's.
  EXPECT_EQ(lines, (std::vector<int>{48, 12, 17, 25, 24, 33, 43, 46}));
  EXPECT_EQ(count_lines(l.diag.format()), 8u);
}

// ---------------------------------------------------------------------------
// One test per bad scene.

class InputBadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(InputBadScene, ReportsEveryExpectedMessage) {
  const fs::path file = kBadDir / (GetParam() + ".yaml");
  const Expectations ex = read_expectations(file);
  ASSERT_FALSE(ex.parts.empty()) << file << " has no '# expect:' line";
  ASSERT_GE(ex.errors, 1) << file << " has no '# errors: N' line";
  // At least one expectation pins the file:line:column prefix.
  const std::string prefix = file.filename().string() + ":";
  EXPECT_TRUE(std::any_of(ex.parts.begin(), ex.parts.end(), [&](const std::string& p) {
    return p.rfind(prefix, 0) == 0 && p.find(": error: ") != std::string::npos;
  })) << file << ": no '# expect:' line gives the 'NAME.yaml:LINE:COL: error: ' prefix";

  auto l = load_file(file);
  ASSERT_FALSE(l.diag.empty()) << file << " was accepted";
  const std::string text = l.diag.format();
  EXPECT_EQ(l.diag.size(), static_cast<std::size_t>(ex.errors)) << text;
  EXPECT_EQ(count_lines(text), l.diag.size()) << "one line per error:\n" << text;
  for (auto& d : l.diag.items()) {
    EXPECT_EQ(d.where.file, file.string()) << d.format();
    EXPECT_GT(d.where.line, 0) << "no position: " << d.format();
    EXPECT_GT(d.where.column, 0) << "no position: " << d.format();
    EXPECT_EQ(d.format().rfind(file.string() + ":" + std::to_string(d.where.line) + ":" +
                                   std::to_string(d.where.column) + ": error: ",
                               0),
              0u)
        << d.format();
  }
  const std::string missing = missing_in_order(text, ex.parts);
  EXPECT_TRUE(missing.empty()) << missing << "reported:\n" << text;
}

INSTANTIATE_TEST_SUITE_P(Folder, InputBadScene, ::testing::ValuesIn(bad_scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// ---------------------------------------------------------------------------
// --set overrides: errors name the override as given, not the scene file.

namespace {
Loaded load_with_set(std::vector<std::string> set, const fs::path& file = kValidSmall) {
  SceneOptions opts;
  opts.set = std::move(set);
  return load_file(file, opts);
}
}  // namespace

TEST(InputSetOverride, WrongTypeNamesTheOverride) {
  auto l = load_with_set({"integrator.dt=fast"});
  ASSERT_EQ(l.diag.size(), 1u) << l.diag.format();
  EXPECT_EQ(l.diag.format(), "--set integrator.dt=fast: error: integrator.dt: expected a number > 0 (s), found 'fast'\n");
  EXPECT_EQ(l.diag.items()[0].where.file, "--set integrator.dt=fast");
  EXPECT_EQ(l.diag.items()[0].where.line, 0);
}

TEST(InputSetOverride, OutOfRangeNamesTheOverride) {
  auto l = load_with_set({"model.fibre_fraction=0.95"});
  EXPECT_EQ(l.diag.format(),
            "--set model.fibre_fraction=0.95: error: model.fibre_fraction: value out of range: expected a number in "
            "(0, 0.9069], found 0.95\n");
}

TEST(InputSetOverride, LaterOverrideOfTheSameKeyIsTheOneNamed) {
  auto l = load_with_set({"integrator.dt=0.05", "integrator.dt=fast"});
  EXPECT_EQ(l.diag.format(), "--set integrator.dt=fast: error: integrator.dt: expected a number > 0 (s), found 'fast'\n");
  // A whole block replaced after a key of it was set: the block's override is named.
  auto m = load_with_set({"integrator.dt=0.05", "integrator={type: velocity_verlet, dt: slow}"});
  EXPECT_EQ(m.diag.format(),
            "--set integrator={type: velocity_verlet, dt: slow}: error: integrator.dt: expected a number > 0 (s), "
            "found 'slow'\n");
  // A key set after its block: the key's override is named for the key only.
  auto n = load_with_set({"integrator={type: velocity_verlet, dt: slow}", "integrator.type=velocity_verlet"});
  EXPECT_EQ(n.diag.format(),
            "--set integrator={type: velocity_verlet, dt: slow}: error: integrator.dt: expected a number > 0 (s), "
            "found 'slow'\n");
}

TEST(InputSetOverride, DotIndexIsCanonicalisedButShownAsGiven) {
  auto l = load_with_set({"bonds.0.kk=1"});
  ASSERT_EQ(l.diag.size(), 1u) << l.diag.format();
  EXPECT_EQ(l.diag.format(),
            "--set bonds.0.kk=1: error: bonds[0].kk: unknown key 'kk' for bond plugin 'central_spring' (did you mean "
            "'k'?); valid keys: k, E, width, family, type\n");
}

TEST(InputSetOverride, MalformedOverrides) {
  struct Case {
    const char* set;
    const char* message;
  } cases[] = {
      {"integrator.dt", "--set integrator.dt: error: expected key.path=value, found 'integrator.dt'\n"},
      {"=3", "--set =3: error: expected key.path=value, found '=3'\n"},
      {"bonds[3].k=1", "--set bonds[3].k=1: error: 'bonds' has 1 entry, no index 3\n"},
      {"bonds.first.k=1", "--set bonds.first.k=1: error: 'bonds' is a list: expected an index, found 'first'\n"},
      {"model.nx.a=1", "--set model.nx.a=1: error: 'model.nx' is a single value, it has no key 'a'\n"},
      {"integrator.dt=[1",
       "--set integrator.dt=[1: error: the value '[1' is not valid YAML: end of sequence flow not found\n"},
  };
  for (auto& c : cases) {
    auto l = load_with_set({c.set});
    EXPECT_EQ(l.diag.format(), c.message) << "--set " << c.set;
  }
}

TEST(InputSetOverride, ErrorsOfFileAndOverridesComeTogether) {
  // unknown_key.yaml has two errors of its own; two bad overrides add two more.
  auto l = load_with_set({"integrator.dt=fast", "nonsense"}, kBadDir / "unknown_key.yaml");
  ASSERT_EQ(l.diag.size(), 4u) << l.diag.format();
  const std::string text = l.diag.format();
  EXPECT_EQ(missing_in_order(text, {"--set nonsense: error: expected key.path=value, found 'nonsense'",
                                    "unknown_key.yaml:20:5: error: bonds[0].kk: unknown key 'kk'",
                                    "unknown_key.yaml:19:5: error: bonds[0]: expected exactly one of k, E",
                                    "--set integrator.dt=fast: error: integrator.dt: expected a number > 0 (s)"}),
            "")
      << text;
}

TEST(InputSetOverride, GoodOverridesChangeTheResolvedScene) {
  SceneOptions opts;
  opts.set = {"integrator.dt=0.05", "damping.type=viscous", "damping.gamma=0.25", "bonds[0].k=2.5"};
  opts.seed = 7;
  auto l = load_file(kValidSmall, opts);
  ASSERT_TRUE(l.diag.empty()) << l.diag.format();
  EXPECT_EQ(l.scene.integrator().params.number("dt"), 0.05);
  ASSERT_NE(l.scene.damping(), nullptr);
  EXPECT_EQ(l.scene.damping()->type, "viscous");
  EXPECT_EQ(l.scene.damping()->params.number("gamma"), 0.25);
  EXPECT_EQ(l.scene.bonds().at(0).params.number("k"), 2.5);
  EXPECT_EQ(l.scene.seed, 7u);
  EXPECT_EQ(l.scene.resolved["seed"].as<std::uint64_t>(), 7u);
  EXPECT_EQ(l.scene.resolved["integrator"]["dt"].as<double>(), 0.05);
}

// ---------------------------------------------------------------------------
// The runner: exit status 2 and the messages on stderr for a bad scene, 0 for a good one.

TEST(InputRunner, CheckBadSceneExitsTwoWithAllMessages) {
  const fs::path f = kBadDir / "many_errors.yaml";
  const Proc p = run_fracdem("check " + quote(f.string()));
  EXPECT_EQ(p.status, 2) << p.err;
  EXPECT_EQ(p.out, "");
  auto parts = read_expectations(f).parts;
  parts.push_back("fracdem: 8 errors in " + f.string() + "; nothing was run\n");
  EXPECT_EQ(missing_in_order(p.err, parts), "") << p.err;
  EXPECT_EQ(count_lines(p.err), 9u) << p.err;  // eight errors and the summary
}

TEST(InputRunner, CheckBadOverrideExitsTwo) {
  const Proc p = run_fracdem("check " + quote(kValidSmall.string()) + " --set integrator.dt=fast");
  EXPECT_EQ(p.status, 2) << p.err;
  EXPECT_EQ(p.err, "--set integrator.dt=fast: error: integrator.dt: expected a number > 0 (s), found 'fast'\n"
                   "fracdem: 1 error in " + kValidSmall.string() + "; nothing was run\n");
}

TEST(InputRunner, CheckLatticeTensionExitsZero) {
  const Proc p = run_fracdem("check " + quote(kLatticeTension.string()));
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(p.err, "");
  // One particle per lattice site: nx × ny (200 × 100 when this was written).
  const YAML::Node raw = YAML::LoadFile(kLatticeTension.string());
  const long n = raw["model"]["nx"].as<long>() * raw["model"]["ny"].as<long>();
  EXPECT_EQ(p.out, kLatticeTension.string() + ": ok (" + std::to_string(n) + " particles)\n");
}

// ---------------------------------------------------------------------------
// The resolved scene (every default filled in) is itself a valid scene.

TEST(InputRoundTrip, ResolvedLatticeTensionReloadsUnchanged) {
  auto first = load_file(kLatticeTension);
  ASSERT_TRUE(first.diag.empty()) << first.diag.format();
  const YAML::Node& r = first.scene.resolved;
  // Defaults the scene file leaves out are filled in (describe_stop, describe_measure,
  // csv/vtk schemas) ...
  const YAML::Node raw = YAML::LoadFile(kLatticeTension.string());
  ASSERT_FALSE(raw["stop"]["check_every"].IsDefined());
  ASSERT_FALSE(raw["measure"].IsDefined());
  EXPECT_EQ(r["stop"]["check_every"].as<std::int64_t>(), 100);
  EXPECT_EQ(r["measure"]["axis"].as<std::string>(), "x");
  EXPECT_EQ(r["plugin_path"].IsDefined(), false);
  // ... and what it gives is kept as given.
  EXPECT_EQ(r["seed"].as<std::uint64_t>(), raw["seed"].as<std::uint64_t>());
  EXPECT_EQ(r["stop"]["broken_in_two"].as<bool>(), raw["stop"]["broken_in_two"].as<bool>());
  EXPECT_EQ(r["stop"]["max_steps"].as<std::int64_t>(), raw["stop"]["max_steps"].as<std::int64_t>());
  EXPECT_EQ(r["model"]["nx"].as<std::int64_t>(), raw["model"]["nx"].as<std::int64_t>());
  EXPECT_EQ(r["model"]["fibre_fraction"].as<double>(), raw["model"]["fibre_fraction"].as<double>());
  EXPECT_FALSE(r["model"]["radius"].IsDefined());  // the other of the exactly-one-of pair stays out
  EXPECT_EQ(r["integrator"]["dt"].as<double>(), raw["integrator"]["dt"].as<double>());
  for (const char* k : {"scale", "shape"})
    EXPECT_EQ(r["fracture"][0]["eps_max"]["weibull"][k].as<double>(),
              raw["fracture"][0]["eps_max"]["weibull"][k].as<double>());
  for (std::size_t k = 0; k < raw["loading"].size(); ++k) {
    EXPECT_EQ(r["loading"][k]["v"][0].as<double>(), raw["loading"][k]["v"][0].as<double>());
    EXPECT_EQ(r["loading"][k]["dofs"].as<std::string>(), raw["loading"][k]["dofs"].as<std::string>());
  }
  ASSERT_EQ(r["output"].size(), raw["output"].size());
  for (std::size_t k = 0; k < raw["output"].size(); ++k)
    EXPECT_EQ(r["output"][k]["every"].as<std::int64_t>(), raw["output"][k]["every"].as<std::int64_t>());

  // Reloaded, the resolved scene is valid and resolves to itself.
  const std::string text = emit_yaml(r);
  PluginCatalog catalog;
  Diagnostics diag;
  Scene again = load_scene_text(text, "resolved.yaml", {}, catalog, diag);
  ASSERT_TRUE(diag.empty()) << diag.format() << "resolved scene:\n" << text;
  EXPECT_EQ(emit_yaml(again.resolved), text);
  EXPECT_EQ(again.seed, first.scene.seed);
  EXPECT_EQ(again.bonds().size(), first.scene.bonds().size());
  EXPECT_EQ(again.loading().size(), raw["loading"].size());
  EXPECT_EQ(again.output().size(), raw["output"].size());
  EXPECT_EQ(again.integrator().params.number("dt"), raw["integrator"]["dt"].as<double>());
}

TEST(InputRoundTrip, ResolvedSmallSceneWithOverridesReloads) {
  SceneOptions opts;
  opts.set = {"damping={type: viscous, gamma: 0.5}", "integrator={type: gear5, dt: 0.01}"};
  auto first = load_file(kValidSmall, opts);
  ASSERT_TRUE(first.diag.empty()) << first.diag.format();
  const std::string text = emit_yaml(first.scene.resolved);
  PluginCatalog catalog;
  Diagnostics diag;
  Scene again = load_scene_text(text, "resolved.yaml", {}, catalog, diag);
  ASSERT_TRUE(diag.empty()) << diag.format() << text;
  EXPECT_EQ(emit_yaml(again.resolved), text);
  EXPECT_EQ(again.integrator().type, "gear5");
  EXPECT_TRUE(again.integrator().params.has("c0"));  // gear5's default filled in
}

// ---------------------------------------------------------------------------
// Lists of sub-blocks (hertz_disk's materials): the resolved scene keeps every
// entry, in the entry schema's key order, and reloads unchanged; --set reaches
// into an entry and its errors name the entry's key.

namespace {
const std::string kMaterialsScene =
    "fracdem: 1\n"
    "model: {type: triangular_lattice, nx: 4, ny: 3, spacing: 1.0, radius: 0.5, density: 1.0}\n"
    "contacts:\n"
    "  - type: hertz_disk\n"
    "    E: 1.0e9\n"
    "    nu: 0.3\n"
    "    materials:\n"
    "      - {nu: 0.25, E: 2.0e11, group: {y_above: 1}}\n"
    "      - {group: {x_below: 0.5, y_below: 0.5}, E: 7.0e10, nu: 0.33, mu: 0.4}\n"
    "integrator: {type: velocity_verlet, dt: 1e-4}\n"
    "stop: {max_steps: 1}\n";
}  // namespace

TEST(InputRoundTrip, ResolvedMaterialsListReloadsUnchanged) {
  PluginCatalog catalog;
  Diagnostics diag;
  Scene first = load_scene_text(kMaterialsScene, "materials.yaml", {}, catalog, diag);
  ASSERT_TRUE(diag.empty()) << diag.format();
  const auto& m = first.contacts().at(0).params.list("materials");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].where(), "contacts[0].materials[0]");
  EXPECT_EQ(m[0].number("E"), 2.0e11);
  EXPECT_FALSE(m[0].has("mu"));  // optional, no fallback: absent
  EXPECT_EQ(*m[1].group("group").x_below, 0.5);
  EXPECT_EQ(m[1].number("mu"), 0.4);
  const std::string text = emit_yaml(first.resolved);
  EXPECT_NE(text.find("{group: {y_above: 1}, E: 200000000000, nu: 0.25}"), std::string::npos) << text;
  Scene again = load_scene_text(text, "resolved.yaml", {}, catalog, diag);
  ASSERT_TRUE(diag.empty()) << diag.format() << text;
  EXPECT_EQ(emit_yaml(again.resolved), text);
  // Without the key, the list's fallback is the empty list, written out as [].
  Diagnostics d2;
  std::string none = kMaterialsScene;
  none.erase(none.find("    materials:"), none.find("integrator:") - none.find("    materials:"));
  Scene plain = load_scene_text(none, "plain.yaml", {}, catalog, d2);
  ASSERT_TRUE(d2.empty()) << d2.format();
  EXPECT_TRUE(plain.contacts().at(0).params.list("materials").empty());
  EXPECT_TRUE(plain.resolved["contacts"][0]["materials"].IsSequence());
  EXPECT_EQ(plain.resolved["contacts"][0]["materials"].size(), 0u);
}

TEST(InputSetOverride, ReachesIntoAListEntry) {
  PluginCatalog catalog;
  Diagnostics diag;
  SceneOptions opts;
  opts.set = {"contacts[0].materials[1].E=soft"};
  load_scene_text(kMaterialsScene, "materials.yaml", opts, catalog, diag);
  EXPECT_EQ(diag.format(), "--set contacts[0].materials[1].E=soft: error: contacts[0].materials[1].E: expected a "
                           "number > 0 (Pa), found 'soft'\n");
  Diagnostics ok;
  opts.set = {"contacts.0.materials.1.E=3e10"};
  Scene s = load_scene_text(kMaterialsScene, "materials.yaml", opts, catalog, ok);
  ASSERT_TRUE(ok.empty()) << ok.format();
  EXPECT_EQ(s.contacts().at(0).params.list("materials").at(1).number("E"), 3e10);
}

// ---------------------------------------------------------------------------
// Hostile scene files (docs/reliability.md "Hostile input").

TEST(InputHostileFile, AFolderGivenAsTheSceneIsNamedAsOne) {
  const Proc p = run_fracdem("check " + quote(kBadDir.string()));
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find(kBadDir.string() + ": error: is a directory, not a scene file"), std::string::npos) << p.err;
}

TEST(InputHostileFile, ControlCharactersAndHugeValuesAreEscapedAndCut) {
  Diagnostics diag;
  PluginCatalog c;
  const std::string huge(100000, 'x');
  load_scene_text("fracdem: 1\nmodel: {type: \"a\\e[2Jb" + huge + "\"}\n", "hostile.yaml", {}, c, diag);
  const std::string text = diag.format();
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << "a raw escape reaches the terminal";
  EXPECT_NE(text.find("unknown generator plugin 'a\\x1b[2Jb"), std::string::npos) << text.substr(0, 300);
  EXPECT_NE(text.find("characters cut"), std::string::npos);
  EXPECT_LT(text.size(), 20000u) << "a 100 kB value echoed whole";
}

TEST(InputHostileFile, AFileOfManyMegabytesIsRefusedBeforeParsing) {
  const fs::path big = fs::path(::testing::TempDir()) / ("fracdem_big_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(big);
    out << "fracdem: 1\nlist: [";
    for (int k = 0; k < 2000000; ++k) out << "1, ";
    out << "1]\n";
  }
  const Proc p = run_fracdem("check " + quote(big.string()));
  fs::remove(big);
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find("bytes; scene files are limited to 4194304 bytes (4 MiB)"), std::string::npos) << p.err;
}

// Options and environment out of range say the real bounds, and a setting the
// runner cannot read is refused or warned about, never ignored in silence.
TEST(InputHostileFile, OptionsAndEnvironmentOutOfRange) {
  Proc p = run_fracdem("run " + quote(kValidSmall.string()) + " --threads 1025");
  EXPECT_EQ(p.status, 1);
  EXPECT_NE(p.err.find("--threads expects a whole number from 1 to 1024, found '1025'"), std::string::npos) << p.err;
  p = run_fracdem("ensemble " + quote(kValidSmall.string()) + " --realizations 2 --jobs 100000");
  EXPECT_EQ(p.status, 1);
  EXPECT_NE(p.err.find("--jobs expects a whole number from 1 to 4096, found '100000'"), std::string::npos) << p.err;
  p = run_fracdem("ensemble " + quote(kValidSmall.string()) + " --realizations 2 --key nope --out " +
                  quote((fs::path(::testing::TempDir()) / "fracdem_never_made").string()));
  EXPECT_EQ(p.status, 1);
  EXPECT_NE(p.err.find("--key nope: observables.csv of"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(fs::path(::testing::TempDir()) / "fracdem_never_made")) << "it ran before it checked";
  p = run_fracdem("check " + quote(kValidSmall.string()));
  ASSERT_EQ(p.status, 0) << p.err;
  const std::string env_bogus = "FRACDEM_MEMORY_LIMIT=bogus " + quote(kRunner);
  int rc = std::system((env_bogus + " check " + quote(kValidSmall.string()) + " >/dev/null 2>&1").c_str());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 2) << "FRACDEM_MEMORY_LIMIT=bogus was ignored";
  const std::string missing = "/nonexistent/fracdem_plugins";
  const fs::path err = fs::path(::testing::TempDir()) / ("fracdem_env_" + std::to_string(::getpid()));
  rc = std::system(("FRACDEM_PLUGIN_PATH=" + missing + " " + quote(kRunner) + " check " + quote(kValidSmall.string()) +
                    " >/dev/null 2>" + quote(err.string())).c_str());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0);
  EXPECT_NE(read_text(err).find("warning: FRACDEM_PLUGIN_PATH names " + missing + ", which is not a folder"),
            std::string::npos) << read_text(err);
  fs::remove(err);
}
