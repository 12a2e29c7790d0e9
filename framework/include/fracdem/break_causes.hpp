#pragma once
// Why a bond broke: an open set. The kernel knows the generic causes of the
// strain/rotation rule (Wittel et al. Eq. 10); every other cause is declared by the
// plugin that breaks bonds for it, in its init(), with a name and a colour:
//
//   void init(fracdem::World& w) override {
//     cause_ = w.break_causes.declare("delamination", {230, 120, 20}, "fracture/my_law");
//   }
//   ... w.break_bond(t, b, cause_);
//
// The name reaches breaks.csv (column `cause`) and the VTK bond frames (the
// code as `break_cause`, the names and colours of every code as field data
// `break_cause_names` and `break_cause_colors`), so ParaView can colour a
// crack by mechanism. Codes are small integers (BondTable::broken holds them):
// the causes of the shipped laws keep the codes they have always had, so
// files and checkpoints of earlier runs read the same; a new name gets the
// next free code from 10 on.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fracdem {

// The code of a cause (BondTable::broken, BreakEvent::cause). The named
// values are the causes of the laws fracdem ships; any declared code is valid.
enum class BreakCause : std::uint8_t {
  Strain = 1, Rotation = 2, Both = 3, Other = 4, Peeling = 5, WallTension = 6, WallBending = 7, PullOut = 8,
  FiberRupture = 9
};

struct BreakCauseInfo {
  std::string name;                  // as written in breaks.csv: lower case, no spaces
  std::array<std::uint8_t, 3> color;  // sRGB, for the VTK field data and plots
  std::string owner;                 // who declared it ("kernel", "fracture/strain_rotation")
};

class BreakCauses {
 public:
  BreakCauses() {
    // The strain/rotation rule's causes, and the cause of a break no law names.
    declare("strain", {214, 39, 40}, "kernel");
    declare("rotation", {31, 119, 180}, "kernel");
    declare("both", {148, 103, 189}, "kernel");
    declare("other", {127, 127, 127}, "kernel");
  }

  // The code of `name`: the one it has if declared already (by anyone: a name
  // means one mechanism), else a new one. Names must be non-empty lower-case
  // words with digits and '_' (they are CSV fields and VTK strings).
  BreakCause declare(std::string_view name, std::array<std::uint8_t, 3> color, std::string_view owner) {
    if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string_view::npos)
      throw std::invalid_argument(std::string(owner) + ": break cause name '" + std::string(name) +
                                  "': expected a lower-case word of letters, digits and '_'");
    if (const int c = find(name); c > 0) return static_cast<BreakCause>(c);
    int code = fixed_code(name);
    if (code == 0) code = next_free();
    if (code > 255)
      throw std::length_error(std::string(owner) + ": break cause '" + std::string(name) +
                              "': the scene declares more than 255 break causes");
    if (static_cast<std::size_t>(code) >= table_.size()) table_.resize(code + 1);
    table_[code] = BreakCauseInfo{std::string(name), color, std::string(owner)};
    return static_cast<BreakCause>(code);
  }

  // The code of a declared name, or 0.
  int find(std::string_view name) const {
    for (std::size_t c = 1; c < table_.size(); ++c)
      if (table_[c].name == name) return static_cast<int>(c);
    return 0;
  }
  // The name of a code; "other" for a code nobody declared.
  const std::string& name(BreakCause c) const {
    const auto k = static_cast<std::size_t>(c);
    return k < table_.size() && !table_[k].name.empty() ? table_[k].name : table_[4].name;
  }
  // By code: entry 0 is empty (intact), and codes nobody declared are empty.
  const std::vector<BreakCauseInfo>& table() const { return table_; }

 private:
  // The codes the shipped laws' causes have always had (files and checkpoints of
  // earlier runs keep their meaning); these names get them whoever declares them.
  static int fixed_code(std::string_view name) {
    constexpr std::string_view kFixed[] = {"",        "strain",       "rotation",     "both",    "other",
                                           "peeling", "wall_tension", "wall_bending", "pullout", "fiber_rupture"};
    for (std::size_t c = 1; c < std::size(kFixed); ++c)
      if (kFixed[c] == name) return static_cast<int>(c);
    return 0;
  }
  int next_free() const {
    int c = 10;
    while (static_cast<std::size_t>(c) < table_.size() && !table_[c].name.empty()) ++c;
    return c;
  }

  std::vector<BreakCauseInfo> table_ = std::vector<BreakCauseInfo>(5);
};

}  // namespace fracdem
