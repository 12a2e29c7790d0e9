// Scene groups: which particles a GroupSelector picks (plugin.hpp, select_members).

#include <stdexcept>

#include "fracdem/plugin.hpp"

namespace fracdem {

std::vector<std::uint32_t> select_members(const World& w, const GroupSelector& g, const std::string& where) {
  std::uint32_t bit = 0;
  if (!g.name.empty()) {
    std::size_t k = 0;
    while (k < w.group_names.size() && w.group_names[k] != g.name) ++k;
    if (k == w.group_names.size()) {
      std::string names;
      for (const auto& n : w.group_names) names += (names.empty() ? "" : ", ") + n;
      throw std::runtime_error(where + ".name: the model has no particle group '" + g.name + "'; " +
                               (names.empty() ? std::string("it names no groups (select by bounds instead)")
                                              : "it has: " + names));
    }
    bit = 1u << k;
  }
  const auto& P = w.particles;
  std::vector<std::uint32_t> out;
  for (std::size_t p = 0; p < P.n; ++p)
    if ((bit == 0 || (P.group[p] & bit)) && g.contains(P.x0[p], P.y0[p])) out.push_back(static_cast<std::uint32_t>(p));
  if (out.empty())
    throw std::runtime_error(where + ": selects no particle; check the " +
                             (g.name.empty() ? std::string("bounds") : "name '" + g.name + "' and the bounds") +
                             " against the model's extent");
  return out;
}

}  // namespace fracdem
