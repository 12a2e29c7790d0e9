#pragma once
// The table of bonds one bond law owns. A law computes its whole table in one
// call and writes each bond's force into that bond's own slot; the kernel then
// sums the slots per particle in a fixed order, so results are bit-identical
// for any thread count (ARCHITECTURE.md, "Data and speed").

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fracdem {

struct BondTable {
  std::string law;     // plugin name, e.g. "central_spring"
  std::string family;  // generator family these bonds came from, e.g. "lattice"

  // Topology and reference state, set when bonds are created.
  std::vector<std::uint32_t> i, j;
  std::vector<std::uint64_t> id;     // element id, unique in the scene (keys random thresholds)
  std::vector<double> rest_length;   // l0
  // Per-bond width h from the generator (GeneratedBond::width); empty when the
  // model gives none and the law's own section applies.
  std::vector<double> width;
  // Per-bond inclination Θ (radians) of the element to the model plane, from the
  // generator (GeneratedBond::inclination): a fibre thrown in 3D
  // (docs/physics.md "Fibre pull-out").
  // Empty when the model gives none (in-plane elements).
  std::vector<double> inclination;
  // 0 while intact; once broken the BreakCause code (1 strain, 2 rotation, 3 both,
  // 4 other, 5 peeling, 6 wall tension, 7 wall bending, 8 pull-out, 9 fibre
  // rupture). A broken bond carries no force.
  std::vector<std::uint8_t> broken;

  // Results of the last force evaluation, written by the law.
  std::vector<double> strain;        // (l - l0) / l0
  std::vector<double> axial_force;   // along n, positive in tension
  std::vector<double> fxi, fyi;      // force on particle i; particle j gets the opposite
  // End rotations relative to the chord, end moments and the shear force on j
  // along t = (−n_y, n_x); empty unless the scene has rotations (beams).
  std::vector<double> phi_i, phi_j, ti, tj, shear_force;
  // Elastic energy of each bond, filled before stage V when a plugin needs it
  // (Needs::bond_energies); empty otherwise.
  std::vector<double> energy;

  // Gather lists: for particle p, adj[adj_offset[p] .. adj_offset[p+1]) holds
  // (bond << 1) | end, end 0 for i and 1 for j, in increasing bond order.
  std::vector<std::uint32_t> adj_offset, adj;

  std::size_t size() const { return i.size(); }
  std::size_t intact() const {
    std::size_t c = 0;
    for (auto b : broken) c += (b == 0);
    return c;
  }

  void add(std::uint32_t a, std::uint32_t b, std::uint64_t element_id, double l0) {
    i.push_back(a);
    j.push_back(b);
    id.push_back(element_id);
    rest_length.push_back(l0);
  }

  // Sizes the result columns once all bonds are added; rotational columns only on request.
  void finalize(std::size_t particle_count, bool rotations) {
    const std::size_t m = size();
    broken.assign(m, 0);
    strain.assign(m, 0.0);
    axial_force.assign(m, 0.0);
    fxi.assign(m, 0.0);
    fyi.assign(m, 0.0);
    if (rotations)
      for (auto* c : {&phi_i, &phi_j, &ti, &tj, &shear_force}) c->assign(m, 0.0);
    adj_offset.assign(particle_count + 1, 0);
    for (std::size_t b = 0; b < m; ++b) {
      ++adj_offset[i[b] + 1];
      ++adj_offset[j[b] + 1];
    }
    for (std::size_t p = 0; p < particle_count; ++p) adj_offset[p + 1] += adj_offset[p];
    adj.assign(2 * m, 0);
    std::vector<std::uint32_t> fill(adj_offset.begin(), adj_offset.end() - 1);
    for (std::size_t b = 0; b < m; ++b) {
      adj[fill[i[b]]++] = static_cast<std::uint32_t>(b << 1);
      adj[fill[j[b]]++] = static_cast<std::uint32_t>((b << 1) | 1u);
    }
  }
};

}  // namespace fracdem
