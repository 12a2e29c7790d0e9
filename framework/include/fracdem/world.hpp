#pragma once
// Everything a step works on: particles, the bond tables of every bond law,
// the clock and the record of breaks. Plugins receive it by reference.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fracdem/bond_table.hpp"
#include "fracdem/break_causes.hpp"
#include "fracdem/contact_table.hpp"
#include "fracdem/random_streams.hpp"
#include "fracdem/state.hpp"

namespace fracdem {

struct BreakEvent {
  std::int64_t step;
  double time;
  std::uint64_t element;  // BondTable::id
  std::uint32_t table;    // index into World::bonds
  std::uint32_t bond;     // index inside that table
  double x, y;            // bond midpoint at the break
  BreakCause cause;
  double bond_strain;     // the element's strain (BondTable::strain) when it broke
  double bond_force;      // and its axial force (BondTable::axial_force)
  // The specimen's strain (observable `strain`) at the step of the break,
  // stamped by the kernel at the end of that step: NaN until then.
  double strain = std::numeric_limits<double>::quiet_NaN();
};

struct World {
  ParticleState particles;
  std::vector<BondTable> bonds;  // one table per bond law, in scene order
  ContactTable contacts;         // candidate pairs of the contact law; empty without one

  double time = 0;
  double dt = 0;
  std::int64_t step = 0;
  // The clock's origin: time = time_origin + (step − step_origin) · dt, one
  // product instead of a running sum, so a run at a fixed Δt has time =
  // step × Δt to the rounding of one product (a sum of 10⁶ steps drifts by
  // ~10⁻¹⁰ relative). Moved to the current step whenever Δt changes.
  double time_origin = 0;
  std::int64_t step_origin = 0;
  std::uint64_t seed = 0;

  // Every break, in the order found. Reserved to the total bond count when the
  // scene is built, so recording a break never allocates in the step loop.
  std::vector<BreakEvent> breaks;
  // Why bonds break: the declared causes, their names and colours (fracdem/break_causes.hpp).
  BreakCauses break_causes;
  // The random-number streams the scene's plugins claimed (fracdem/random.hpp).
  RandomStreams random_streams;

  // Extent of the represented material perpendicular to x and to y (plane
  // model, unit thickness): the cross-sections that turn forces into stresses.
  double section_x = 1.0, section_y = 1.0;

  // Named particle groups of the generator: bit k of ParticleState::group is
  // membership of group_names[k] (scene groups select them by {name: ...}).
  std::vector<std::string> group_names;

  std::size_t broken_count() const { return breaks.size(); }

  // Marks bond b of table t broken and records why. Thread-unsafe by design:
  // fracture laws decide in parallel and record serially, in bond order.
  void break_bond(std::uint32_t t, std::uint32_t b, BreakCause cause) {
    BondTable& tab = bonds[t];
    if (tab.broken[b]) return;
    tab.broken[b] = static_cast<std::uint8_t>(cause);
    const auto& p = particles;
    breaks.push_back(BreakEvent{step, time, tab.id[b], t, b, 0.5 * (p.x[tab.i[b]] + p.x[tab.j[b]]),
                                0.5 * (p.y[tab.i[b]] + p.y[tab.j[b]]), cause, tab.strain[b], tab.axial_force[b]});
  }
};

}  // namespace fracdem
