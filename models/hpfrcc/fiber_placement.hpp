#pragma once
// Fibres thrown on the random lattice of the HPFRCC model (Wittel et al. "Fracture in
// HPFRCC"; docs/physics.md "Fibre placement"; docs/models/hpfrcc.md).
//
// The composite holds fibres of length L_f and cross-section h_f per unit
// thickness at a volume fraction v_f: N = round(v_f A / (h_f L_f)) fibres in a
// specimen of area A (unit thickness; a fibre's volume is h_f L_f whatever its
// orientation). Each fibre k is thrown in 3D:
//  - inclination Θ to the model plane: `isotropic` directions (sin Θ uniform in
//    [0, 1): the out-of-plane component of a uniform unit vector is uniform),
//    `planar` (Θ = 0) or a fixed angle;
//  - in-plane direction φ uniform in [0, π).
// Its projection on the plane has length L2D = L_f cos Θ. Only fibres with
// L2D > L_c bridge at least one cell and are represented (seed: "L2D = cos(Θ) L_f
// > L_c"); the others are dropped, so the represented content is v_f times the
// kept fraction, √(1 − (L_c/L_f)²) for isotropic fibres.
// A kept fibre gets a centre uniform in the specimen; the centre is drawn again
// (up to kMaxPositionDraws times) while an end lies outside the material
// (outline or notch: the fibres of a moulded specimen lie inside it), while both
// ends move to the same particle, or while the bonded length l0 between the
// two particle centres nearest the ends (seed: "first moved and bonded to the
// nearest particle centres before their real initial length is calculated") is
// not longer than L_c: no represented fibre is shorter than a cell.
// Random numbers: fracdem::uniform01(seed, k, stream) with streams from
// kFiberStream on, apart from the lattice's streams; so fibre k is the same fibre
// whatever the other fibres do and on any machine.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fracdem/schema.hpp"
#include "fracdem/state.hpp"

namespace fracdem::hpfrcc {

enum class Inclination { Isotropic, Planar, Fixed };

struct FiberSpec {
  double volume_fraction = 0;  // v_f of the composite
  double length = 0;           // L_f (m)
  double width = 0;            // h_f: cross-section per unit thickness (m)
  double cell = 0;             // L_c: the lattice spacing (m)
  Inclination inclination = Inclination::Isotropic;
  double angle = 0;            // Θ for Inclination::Fixed (radians)
};

struct PlacedFiber {
  std::uint32_t i = 0, j = 0;  // particles nearest the two ends
  double theta = 0;            // inclination Θ to the plane (radians)
  double phi = 0;              // in-plane direction (radians)
  double cx = 0, cy = 0;       // thrown centre
  double rest_length = 0;      // l0 between the two particle centres
};

struct FiberStats {
  std::size_t thrown = 0;          // N from v_f
  std::size_t short_dropped = 0;   // L2D ≤ L_c
  std::size_t placed = 0;          // represented fibres
  std::size_t position_redraws = 0;
  double area = 0;                 // specimen area A
  double placed_fraction = 0;      // placed h_f L_f / A
};

inline constexpr std::uint64_t kFiberStream = 1000;
inline constexpr int kMaxPositionDraws = 1000;

// Throws the fibres over the particles P (centres x, y) of a specimen of the given
// area inside the bounding box [0, width] × [0, height]; in_material tells whether
// a point is material (outline and notches). `where` names the scene key in errors.
FiberStats place_fibers(const FiberSpec& spec, double width, double height, double area,
                        const std::function<bool(double, double)>& in_material, const ParticleState& P,
                        std::uint64_t seed, const std::string& where, std::vector<PlacedFiber>& out);

// A fibre the scene places by hand (`fibers` list: a pull-out test): from its two
// ends (m) and inclination, bonded to the particle centres nearest the ends
// (lowest index on a tie); `where` names the list entry in the error when both
// ends fall on one particle.
PlacedFiber place_listed_fiber(const ParticleState& P, Vec2 from, Vec2 to, double theta, const std::string& where);

// The fraction of isotropic fibres with L_f cos Θ > L_c, 1 − P(sin Θ ≥ √(1 − c²)) = √(1 − c²), c = L_c/L_f.
double isotropic_kept_fraction(double cell, double length);

}  // namespace fracdem::hpfrcc
