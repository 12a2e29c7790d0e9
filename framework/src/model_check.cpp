#include "model_check.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "build_error.hpp"

namespace fracdem {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The block's numbers that are likely the cause: not finite, or so large or
// small that a product or an inverse of them leaves the doubles.
std::string extreme_parameters(const Params& p) {
  std::string out;
  for (const auto& [name, value] : p.values()) {
    const double* v = std::get_if<double>(&value);
    if (!v) continue;
    const double a = std::fabs(*v);
    if (std::isfinite(*v) && (a == 0 || (a >= 1e-100 && a <= 1e100))) continue;
    out += (out.empty() ? "" : ", ") + name + " = " + num(*v);
  }
  return out.empty() ? std::string() : " (" + out + ")";
}

// A value a step divides by: positive, finite, and with a finite inverse.
bool usable(double v) { return std::isfinite(v) && v >= DBL_MIN && std::isfinite(1.0 / v); }

void refuse(const Block& b, const std::string& what, const std::string& made_by) {
  fail(b, "", what + "; it must be a positive, finite number (not subnormal): " + made_by +
                  extreme_parameters(b.params));
}

}  // namespace

void check_particles(const Scene& scene, const ParticleState& P) {
  const Block& model = scene.model();
  const std::string from = "the model's particles come from '" + model.type + "': check its density and sizes";
  for (std::size_t p = 0; p < P.n; ++p) {
    if (!std::isfinite(P.x[p]) || !std::isfinite(P.y[p]))
      fail(model, "", "particle " + std::to_string(p) + " is at (" + num(P.x[p]) + ", " + num(P.y[p]) +
                          "): positions must be finite" + extreme_parameters(model.params));
    if (!usable(P.mass[p])) refuse(model, "particle " + std::to_string(p) + " has mass " + num(P.mass[p]), from);
    if (!usable(P.radius[p])) refuse(model, "particle " + std::to_string(p) + " has radius " + num(P.radius[p]), from);
    // An inertia of 0 is a particle that does not turn (inverse 0); anything else must be usable.
    if (P.has_rotations && P.inertia[p] != 0 && !usable(P.inertia[p]))
      refuse(model, "particle " + std::to_string(p) + " has moment of inertia " + num(P.inertia[p]), from);
  }
  // Two particles at one place have no direction between them (contact and
  // bond normals are 0/0): sorted by position, equal neighbours are found in n log n.
  std::vector<std::size_t> order(P.n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return P.x[a] < P.x[b] || (P.x[a] == P.x[b] && P.y[a] < P.y[b]); });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::size_t a = order[k - 1], b = order[k];
    if (P.x[a] == P.x[b] && P.y[a] == P.y[b])
      fail(model, "", "particles " + std::to_string(std::min(a, b)) + " and " + std::to_string(std::max(a, b)) +
                          " are both at (" + num(P.x[a]) + ", " + num(P.y[a]) +
                          "): two particles cannot share a position (check the model's sizes and spacing)" +
                          extreme_parameters(model.params));
  }
}

void check_bonds(const Scene& scene, const World& w) {
  const auto& laws = scene.bonds();
  for (std::size_t t = 0; t < w.bonds.size() && t < laws.size(); ++t) {
    const BondTable& tab = w.bonds[t];
    for (std::size_t b = 0; b < tab.size(); ++b)
      if (!usable(tab.rest_length[b]))
        refuse(scene.model(),
               "bond " + std::to_string(b) + " of " + laws[t].path + " (particles " + std::to_string(tab.i[b]) +
                   " and " + std::to_string(tab.j[b]) + ") has rest length " + num(tab.rest_length[b]),
               "the rest lengths are the distances the model '" + scene.model().type + "' puts between particles");
  }
}

void check_model(const Scene& scene, const World& world) {
  check_particles(scene, world.particles);
  check_bonds(scene, world);
}

}  // namespace fracdem
