// A checkpoint that cannot be trusted is refused with a message, never read
// past its end and never half applied (docs/reliability.md): truncated at any
// length, any byte damaged, a newer format, another kernel ABI, other plugin
// versions, another scene (the message lists what differs), another model.

#include <cstring>
#include <set>

#include "checkpoint_file.hpp"
#include "harness.hpp"
#include "run_files.hpp"

using fracdem::CheckpointError;
using fracdem::CheckpointSection;
using fracdem::parse_checkpoint;
using fracdem::serialize_checkpoint;
using namespace fracdem::test;

namespace {

std::string scene(const std::string& E = "100.0", int nx = 4) {
  return "fracdem: 1\nseed: 3\n"
         "model: {type: square_lattice, nx: " + std::to_string(nx) + ", ny: 3, spacing: 1.0, density: 1.0}\n"
         "bonds: [{type: timoshenko_beam, E: " + E + ", width: 0.3}]\n"
         "fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}, theta_max: 0.1}]\n"
         "loading: [{type: velocity, group: {x_above: 2.5}, v: [0.5, 0]}]\n"
         "integrator: {type: gear5, dt: 0.005}\n"
         "stop: {max_steps: 100}\n";
}

std::vector<CheckpointSection> checkpoint_after(const std::string& text, int steps) {
  auto b = build(text);
  b.sim->prepare();
  for (int s = 0; s < steps; ++s) b.sim->step();
  return b.sim->checkpoint();
}

std::string refusal(const std::string& bytes) {
  try {
    parse_checkpoint(bytes, "ck.fdc");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

std::string restore_error(const std::string& text, std::vector<CheckpointSection> sections, bool allow = false) {
  auto b = build(text);
  try {
    b.sim->restore(sections, "ck.fdc", allow);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

void set_text(std::vector<CheckpointSection>& s, const std::string& name, const std::string& text) {
  for (auto& x : s)
    if (x.name == name) x.bytes = text, x.count = text.size();
}

TEST(CheckpointFile, RoundTripKeepsEverySectionBitForBit) {
  const auto s = checkpoint_after(scene(), 10);
  const auto back = parse_checkpoint(serialize_checkpoint(s), "ck.fdc");
  ASSERT_EQ(back.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(back[k].name, s[k].name);
    EXPECT_EQ(back[k].type, s[k].type);
    EXPECT_EQ(back[k].count, s[k].count);
    EXPECT_TRUE(back[k].bytes == s[k].bytes) << s[k].name;
  }
  EXPECT_GT(s.size(), 40u);  // kernel columns, run state, the plugins' own (gear5's r2..r5)
  std::set<std::string> names;
  for (const auto& x : s) names.insert(x.name);
  EXPECT_TRUE(names.count("plugin/integrator/gear5/r5")) << "the integrator's higher derivatives are saved";
}

TEST(CheckpointFile, EveryTruncationIsRefusedWithAMessage) {
  const std::string bytes = serialize_checkpoint(checkpoint_after(scene(), 3));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string why = refusal(bytes.substr(0, n));
    ASSERT_FALSE(why.empty()) << "a checkpoint cut at " << n << " of " << bytes.size() << " bytes was accepted";
    ASSERT_TRUE(why.find("truncated") != std::string::npos || why.find("not a fracdem checkpoint") != std::string::npos)
        << n << ": " << why;
  }
}

TEST(CheckpointFile, EveryDamagedByteIsRefused) {
  const std::string bytes = serialize_checkpoint(checkpoint_after(scene(), 3));
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string bad = bytes;
    bad[k] = static_cast<char>(bad[k] ^ 0x5a);
    ASSERT_FALSE(refusal(bad).empty()) << "a checkpoint with byte " << k << " damaged was accepted";
  }
  std::string bad = bytes;
  bad[bytes.size() / 2] ^= 1;
  EXPECT_NE(refusal(bad).find("corrupted: the checksum does not match"), std::string::npos) << refusal(bad);
}

// FNV-1a from its real offset basis: the published test vectors.
TEST(CheckpointFile, TheChecksumIsFnv1a64) {
  EXPECT_EQ(fracdem::checkpoint_checksum("", 0), 14695981039346656037ull);
  EXPECT_EQ(fracdem::checkpoint_checksum("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fracdem::checkpoint_checksum("foobar", 6), 0x85944171f73967e8ull);
}

// Format 1 checksums started from the basis with its last digit lost; such
// files are still read (docs/reliability.md).
TEST(CheckpointFile, Format1FilesAreStillRead) {
  const auto sections = checkpoint_after(scene(), 3);
  std::string bytes = serialize_checkpoint(sections);
  bytes[8] = 1;
  const std::size_t body = bytes.size() - 16;
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < body; ++k) h = (h ^ static_cast<unsigned char>(bytes[k])) * 1099511628211ull;
  std::memcpy(bytes.data() + body, &h, 8);
  const auto back = parse_checkpoint(bytes, "old.fdc");
  ASSERT_EQ(back.size(), sections.size());
  for (std::size_t k = 0; k < back.size(); ++k) EXPECT_EQ(back[k].bytes, sections[k].bytes) << sections[k].name;
  bytes[8] = 2;  // the same bytes claiming format 2: the checksum no longer matches
  EXPECT_NE(refusal(bytes).find("checksum does not match"), std::string::npos);
}

TEST(CheckpointFile, BytesAppendedAfterTheEndAreNotCalledACutShortFile) {
  const std::string bytes = serialize_checkpoint(checkpoint_after(scene(), 3)) + "junk!";
  EXPECT_NE(refusal(bytes).find("corrupted: 5 bytes follow its FRACDEME end marker (something was appended to the "
                                "file)"),
            std::string::npos) << refusal(bytes);
}

TEST(CheckpointFile, AMissingFileSaysWhy) {
  try {
    fracdem::read_checkpoint_file("no/such/step_000000000001.fdc");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read checkpoint no/such/step_000000000001.fdc: No such file or "
                                         "directory"),
              std::string::npos) << e.what();
  }
}

TEST(CheckpointFile, ANewerFormatIsRefusedNamingBothFormats) {
  std::string bytes = serialize_checkpoint(checkpoint_after(scene(), 3));
  bytes[8] = 7;  // the u32 format after the magic
  const std::string why = refusal(bytes);
  EXPECT_NE(why.find("format 7 by a newer fracdem"), std::string::npos) << why;
  EXPECT_NE(why.find("reads formats up to " + std::to_string(fracdem::kCheckpointFormat)), std::string::npos) << why;
  EXPECT_NE(refusal("some text, not a checkpoint").find("not a fracdem checkpoint"), std::string::npos);
}

TEST(CheckpointRestore, AChangedSceneIsRefusedListingWhatDiffers) {
  const auto s = checkpoint_after(scene(), 10);
  const std::string why = restore_error(scene("120.0"), s);
  EXPECT_NE(why.find("bonds[0].E: 100 in the checkpoint, 120 now"), std::string::npos) << why;
  EXPECT_NE(why.find("--allow-changes"), std::string::npos) << why;
  // With the override it restarts, and says so.
  auto b = build(scene("120.0"));
  EXPECT_NO_THROW(b.sim->restore(s, "ck.fdc", true));
  ASSERT_FALSE(b.sim->warnings().empty());
  EXPECT_NE(b.sim->warnings().back().find("restarting despite a change"), std::string::npos);
  // stop may change: a longer run of the same scene restarts without a word.
  std::string longer = scene();
  longer.replace(longer.find("max_steps: 100"), 14, "max_steps: 900");
  EXPECT_EQ(restore_error(longer, s), "");
}

TEST(CheckpointRestore, AnotherPluginVersionOrKernelAbiIsRefused) {
  auto s = checkpoint_after(scene(), 10);
  std::string plugins;
  for (const auto& x : s)
    if (x.name == "meta/plugins") plugins = x.bytes;
  const auto at = plugins.find("timoshenko_beam ");
  ASSERT_NE(at, std::string::npos) << plugins;
  const auto eol = plugins.find('\n', at);
  auto older = s;
  set_text(older, "meta/plugins", plugins.substr(0, at) + "timoshenko_beam 0.9.0" + plugins.substr(eol));
  const std::string why = restore_error(scene(), older);
  EXPECT_NE(why.find("plugin bonds[0] bond/timoshenko_beam 0.9.0 in the checkpoint, bonds[0] bond/timoshenko_beam"),
            std::string::npos) << why;

  auto abi = s;
  for (auto& x : abi)
    if (x.name == "meta/abi") {
      const std::int64_t other = fracdem::kAbiVersion - 1;
      std::memcpy(x.bytes.data(), &other, 8);
    }
  const std::string why_abi = restore_error(scene(), abi, true);  // no override for the layout
  EXPECT_NE(why_abi.find("(kernel ABI " + std::to_string(fracdem::kAbiVersion - 1) + ")"), std::string::npos) << why_abi;
  EXPECT_NE(why_abi.find("(kernel ABI " + std::to_string(fracdem::kAbiVersion) + ")"), std::string::npos) << why_abi;
}

TEST(CheckpointRestore, AnotherModelIsRefusedEvenWithTheOverride) {
  const auto s = checkpoint_after(scene(), 10);
  const std::string why = restore_error(scene("100.0", 5), s);
  EXPECT_NE(why.find("model.nx: 4 in the checkpoint, 5 now"), std::string::npos) << why;
  const std::string forced = restore_error(scene("100.0", 5), s, true);
  EXPECT_NE(forced.find("the checkpoint has 12 particles, this scene builds 15"), std::string::npos) << forced;
}

// A valid checksum does not make impossible values possible.
TEST(CheckpointRestore, AHandEditedClockIsRefused) {
  const auto s = checkpoint_after(scene(), 10);
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{{"meta/dt", -0.005},
                                                                                {"meta/time", std::nan("")}}) {
    auto edited = s;
    for (auto& x : edited)
      if (x.name == name) std::memcpy(x.bytes.data(), &value, 8);
    const std::string why = restore_error(scene(), edited);
    EXPECT_NE(why.find("ck.fdc: its clock is impossible"), std::string::npos) << name << ": " << why;
  }
  auto step = s;
  for (auto& x : step)
    if (x.name == "meta/step") {
      const std::int64_t v = -3;
      std::memcpy(x.bytes.data(), &v, 8);
    }
  EXPECT_NE(restore_error(scene(), step).find("(step -3,"), std::string::npos) << restore_error(scene(), step);
}

TEST(CheckpointRunner, RestartTakesTheNewestReadableCheckpointOfAFolder) {
  const fs::path root = fs::temp_directory_path() / ("fracdem_ck_folder_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  {
    std::ofstream(root / "s.yaml") << scene() << "checkpoint: {every: 20, keep: 5}\noutput: [{type: csv, every: 10}]\n";
  }
  std::string out;
  ASSERT_EQ(fracdem_run({(root / "s.yaml").string(), "--out", (root / "run").string(), "--quiet"}, &out), 0) << out;
  auto cks = checkpoints_of(root / "run");
  ASSERT_EQ(cks.size(), 5u);  // keep: 5 of the 100 / 20
  // The newest cut short, as by a crash of the disk: the one before it is used.
  const std::string newest = read_bytes(cks.back());
  std::ofstream(cks.back(), std::ios::binary | std::ios::trunc) << newest.substr(0, newest.size() / 2);
  ASSERT_EQ(fracdem_run({"--restart", (root / "run" / "checkpoints").string()}, &out), 0) << out;
  EXPECT_NE(out.find("warning: skipping " + cks.back().string() + ": truncated"), std::string::npos) << out;
  EXPECT_NE(out.find("restarting from " + cks[cks.size() - 2].string() + " (step 80"), std::string::npos) << out;
  // No file at all: exit 2, nothing run.
  EXPECT_EQ(fracdem_run({"--restart", (root / "nothing.fdc").string()}, &out), 2);
  EXPECT_NE(out.find("cannot read checkpoint"), std::string::npos) << out;
  fs::remove_all(root);
}

}  // namespace
