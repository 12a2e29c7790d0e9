// Generator `hpfrcc`: high-performance fibre-reinforced cement composite (Wittel et al.
// "Fracture in HPFRCC"; docs/models/hpfrcc.md). The matrix is the random
// lattice of Moukarzel and Herrmann (models/random_lattice: Voronoi polygons of
// a jittered lattice, bonded along the lattice's connectivity with the common
// side as beam width), family `matrix`; the fibres are thrown on it
// (fiber_placement.hpp), family `fiber`, each bond carrying the fibre's
// cross-section h_f as width and its inclination Θ to the plane, for the
// fiber_pullout law (docs/physics.md "Fibre pull-out").

#include <cmath>
#include <stdexcept>
#include <string>

#include "fiber_placement.hpp"
#include "fracdem/plugin.hpp"
#include "random_lattice/random_lattice.hpp"

namespace {

namespace rl = fracdem::random_lattice;
namespace hp = fracdem::hpfrcc;

constexpr double kDegree = 3.14159265358979323846 / 180.0;

class Hpfrcc final : public fracdem::Generator {
 public:
  explicit Hpfrcc(const fracdem::Params& p) : lattice_(rl::spec_from(p)), where_(p.where()) {
    const auto& listed = p.list("fibers");
    for (std::size_t k = 0; k < listed.size(); ++k)
      listed_.push_back(Listed{listed[k].vec2("from"), listed[k].vec2("to"), listed[k].number("inclination") * kDegree,
                               listed[k].where()});
    fibers_.volume_fraction = p.number("fiber_volume_fraction");
    fibers_.cell = lattice_.spacing;
    const std::string& inc = p.string("fiber_inclination");
    fibers_.inclination = inc == "planar" ? hp::Inclination::Planar
                          : inc == "fixed" ? hp::Inclination::Fixed
                                           : hp::Inclination::Isotropic;
    if (fibers_.volume_fraction > 0 || !listed_.empty()) {
      if (!p.has("fiber_width"))
        throw std::runtime_error(where_ + ".fiber_width: required with fibres (fiber_volume_fraction > 0 or a fibers "
                                 "list): the cross-section of every fibre bond");
      fibers_.width = p.number("fiber_width");
    }
    if (fibers_.volume_fraction > 0) {
      if (!p.has("fiber_length"))
        throw std::runtime_error(where_ + ".fiber_length: required with fiber_volume_fraction > 0 (found " +
                                 std::to_string(fibers_.volume_fraction) + ")");
      fibers_.length = p.number("fiber_length");
      if (!(fibers_.length > fibers_.cell))
        throw std::runtime_error(where_ + ".fiber_length: expected a fibre longer than the lattice spacing " +
                                 std::to_string(fibers_.cell) + " m (shorter fibres bridge no cell), found " +
                                 std::to_string(fibers_.length));
    }
    if (fibers_.inclination == hp::Inclination::Fixed) {
      if (!p.has("fiber_angle"))
        throw std::runtime_error(where_ + ".fiber_angle: required with fiber_inclination: fixed");
      fibers_.angle = p.number("fiber_angle") * kDegree;
    } else if (p.has("fiber_angle")) {
      throw std::runtime_error(where_ + ".fiber_angle: only with fiber_inclination: fixed (found fiber_inclination: " +
                               inc + ")");
    }
  }

  static void describe(fracdem::Schema& s) {
    rl::describe(s);
    s.number("fiber_volume_fraction").unit("1").min(0).max(1).fallback(0.0).doc(
        "v_f: fibre volume per specimen volume; N = round(v_f A / (h_f L_f)) fibres are thrown, those with "
        "L_f cos Θ ≤ L_c dropped");
    s.number("fiber_length").unit("m").positive().doc("L_f: fibre length (Wittel et al.'s L_f/L_c = 8)");
    s.number("fiber_width").unit("m").positive().doc(
        "h_f: fibre cross-section per unit thickness (the bond width of the fiber family)");
    s.string("fiber_inclination").choices({"isotropic", "planar", "fixed"}).fallback(std::string("isotropic")).doc(
        "inclination Θ of the fibres to the plane: isotropic 3D directions (sin Θ uniform), planar (Θ = 0), or "
        "fixed (fiber_angle)");
    s.number("fiber_angle").unit("deg").min(0).max(90, true).doc("Θ for fiber_inclination: fixed");
    s.list("fibers", [](fracdem::Schema& f) {
       f.vec2("from").unit("m").required().doc("one end; bonded to the nearest particle centre");
       f.vec2("to").unit("m").required().doc("the other end");
       f.number("inclination").unit("deg").min(0).max(90, true).fallback(0.0).doc("Θ to the model plane");
     })
        .fallback(fracdem::ParamList{})
        .doc("fibres placed by hand, in addition to the thrown ones (a single-fibre pull-out test)");
  }

  void generate(std::uint64_t seed, fracdem::GeneratedModel& m) override {
    rl::generate(lattice_, seed, m, "matrix");
    m.families.push_back("fiber");
    const auto family = static_cast<std::uint16_t>(m.families.size() - 1);
    double area = lattice_.width() * lattice_.height();
    for (const auto& n : lattice_.notches) area -= n.width * n.depth;  // the slots are empty
    std::vector<hp::PlacedFiber> fibers;
    const rl::Spec& spec = lattice_;
    hp::place_fibers(fibers_, spec.width(), spec.height(), area,
                     [&spec](double x, double y) { return spec.in_material(x, y); }, m.particles, seed, where_, fibers);
    for (const auto& l : listed_) {
      if (!spec.in_material(l.from.x, l.from.y) || !spec.in_material(l.to.x, l.to.y))
        throw std::runtime_error(l.where + ": both ends must lie in the specimen (outside notches)");
      fibers.push_back(hp::place_listed_fiber(m.particles, l.from, l.to, l.theta, l.where));
    }
    m.bonds.reserve(m.bonds.size() + fibers.size());
    for (const auto& f : fibers) {
      fracdem::GeneratedBond b{f.i, f.j, family, fibers_.width};
      b.inclination = f.theta;
      m.bonds.push_back(b);
    }
  }

  // The lattice and N = v_f A / (h_f L_f) fibres (the count placement aims at).
  Size estimate() const override {
    const double n = double(lattice_.nx) * double(lattice_.ny), a = n * lattice_.spacing * lattice_.spacing;
    const double fibres = fibers_.volume_fraction > 0 && fibers_.width > 0 && fibers_.length > 0
                              ? fibers_.volume_fraction * a / (fibers_.width * fibers_.length)
                              : double(listed_.size());
    return {n, (lattice_.hexagonal ? 3.0 : 2.0) * n + fibres, (lattice_.hexagonal ? 6.0 : 4.0) * n * 1.5};
  }

 private:
  struct Listed {
    fracdem::Vec2 from, to;
    double theta;
    std::string where;
  };
  rl::Spec lattice_;
  hp::FiberSpec fibers_;
  std::vector<Listed> listed_;
  std::string where_;
};

}  // namespace

FRACDEM_PLUGIN(fracdem::family::generator, "hpfrcc", "1.0.0", Hpfrcc,
               "fibre-reinforced cement composite: random Voronoi lattice (family matrix) with fibres thrown at a "
               "volume fraction (family fiber), Wittel et al. 'Fracture in HPFRCC', docs/models/hpfrcc.md")
