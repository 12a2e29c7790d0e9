#pragma once
// The extension points. A plugin is one class deriving from one of the bases
// below plus one FRACDEM_PLUGIN(...) line; the kernel calls each plugin once
// per step (never per bond or per contact).

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fracdem/bond_table.hpp"
#include "fracdem/checkpoint.hpp"
#include "fracdem/contact_table.hpp"
#include "fracdem/schema.hpp"
#include "fracdem/version.hpp"
#include "fracdem/world.hpp"

namespace fracdem {

// What a plugin asks of the kernel; the pipeline is derived from these. A need
// nobody can meet is a BuildError naming the plugin that has it and the one
// that cannot serve it.
struct Needs {
  bool rotations = false;      // rotational degrees of freedom (θ, ω, torque, inertia)
  // BondTable::energy of every bond table, filled before stage V (an energy
  // fracture criterion); every bond law of the scene must give it (BondLaw::bond_energies).
  bool bond_energies = false;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  virtual Needs needs() const { return {}; }
  // Checkpoint and restart (fracdem/checkpoint.hpp, docs/reliability.md). A
  // plugin whose members change during a run saves them here; restore() gets
  // them back on a freshly built scene, after init() and after the kernel has
  // put back the particles and tables, before the first step of the restarted
  // run (an output's open() comes after it, so it knows it resumes). What
  // init() derives from the scene and the seed alone need not be saved.
  virtual void save(CheckpointWriter& out) const { (void)out; }
  virtual void restore(const CheckpointReader& in) { (void)in; }
};

// Bond (Wittel et al. Eqs. 1–3): a cohesive element between two particles.
class BondLaw : public Plugin {
 public:
  // Called once after the table's topology and rest lengths are set.
  virtual void init(World& world, BondTable& table) { (void)world; (void)table; }
  // Writes strain, axial_force and the force (and torque) slots of every bond.
  // A broken bond must get zero slots.
  virtual void compute(const ParticleState& p, BondTable& table) = 0;
  // Elastic energy stored in the intact bonds (called on observation steps only).
  virtual double energy(const ParticleState& p, const BondTable& table) const = 0;
  // The elastic energy of each bond (0 for a broken one) into out[0 .. size):
  // a law that can give it says so with gives_bond_energies(). The kernel calls
  // it before stage V when a plugin needs bond energies (Needs::bond_energies),
  // with the forces of the step just evaluated; it must agree with energy().
  virtual bool gives_bond_energies() const { return false; }
  virtual void bond_energies(const ParticleState& p, const BondTable& table, double* out) const {
    (void)p, (void)table, (void)out;
  }
  // History (irreversible slip, plasticity): a law with has_history() true gets
  // commit() once after every accepted step, the forces of that step just
  // evaluated, before the fracture laws. It updates its history there and never
  // in compute(), which must stay a pure function of the state and the
  // committed history: compute() also runs for rejected steps and probes.
  // commit() may end bonds (World::break_bond with `table`, this law's index
  // in World::bonds) and returns how many it ended.
  virtual bool has_history() const { return false; }
  virtual std::size_t commit(World& world, std::uint32_t table) { (void)world; (void)table; return 0; }
  // Linear statics (quasi_static method one_break, docs/physics.md "One break at
  // a time"): the element's stiffness in the reference configuration (x0, y0,
  // θ0), the Hessian of its energy there. linear_stiffness_dofs() is the number
  // of dofs per end the matrix spans: 2 for (x, y), 3 for (x, y, θ); 0 (the
  // default): the law cannot be treated exactly (nonlinear, history,
  // prestress), and one_break refuses it. linear_stiffness() writes bond b's
  // matrix, row-major, (2·dofs)², over (x_i, y_i, [θ_i,] x_j, y_j, [θ_j]);
  // the kernel skips broken bonds. For a small displacement u it must agree
  // with compute(): K u = the forces (and moments) compute() gives, to O(u²).
  virtual int linear_stiffness_dofs() const { return 0; }
  virtual void linear_stiffness(const ParticleState& p, const BondTable& table, std::size_t b, double* K) const {
    (void)p, (void)table, (void)b, (void)K;
  }
};

// Contact (Wittel et al. Eqs. 4–6): a law between touching particles that no intact bond
// joins. The kernel's broad phase fills the table's candidate pairs; the law
// computes all of them in one call.
class ContactLaw : public Plugin {
 public:
  virtual void init(World& world) { (void)world; }
  // Writes overlap, normal_force and the force (and moment) slots of every
  // candidate pair; a pair that does not touch gets zero slots.
  virtual void compute(const ParticleState& p, ContactTable& table) = 0;
  // Elastic energy stored in the touching pairs (observation steps only).
  virtual double energy(const ParticleState& p, const ContactTable& table) const = 0;
};

// A rigid wall (half-plane, segment) that particles touch. It moves as it is told
// (by its own prescribed velocity) and reports the force it carries: the sum of
// what its contacts push on it, for load–displacement curves.
// An axis-aligned box of the plane.
struct Box2 {
  Vec2 lo, hi;
};

class Wall : public Plugin {
 public:
  virtual void init(World& world) { (void)world; }
  // Adds the contact forces (and moments) of the wall at time t to the particles.
  virtual void add_forces(World& world, double t) = 0;
  // Force the particles exert on the wall at the last evaluation.
  virtual Vec2 force() const = 0;
  // True if the wall has a prescribed velocity (a quasi-static run cannot hold it yet).
  virtual bool moving() const { return false; }
  // How far the wall has moved from its scene position at time t (the
  // deflection of a loading pin in a load–deflection curve).
  virtual Vec2 displacement(double t) const { (void)t; return Vec2{0, 0}; }
  // Elastic energy stored in the wall's contacts (observation steps only).
  virtual double energy(const World& world, double t) const = 0;
  // The wall's surface as drawn by the outputs (VTK): a polyline at time t.
  // An unbounded wall (a half-plane) is drawn across `view`, the region the
  // drawing must cover (the particles' bounding box with a margin). Empty:
  // the wall is not drawn.
  virtual std::vector<Vec2> outline(double t, const Box2& view) const {
    (void)t, (void)view;
    return {};
  }
};

// FractureLaw (Wittel et al. Eq. 10): decides which bonds break after a step.
class FractureLaw : public Plugin {
 public:
  virtual void init(World& world) { (void)world; }
  // Breaks what must break (World::break_bond) and returns how many broke.
  virtual std::size_t check(World& world) = 0;
  // The load factor at which an element breaks (quasi_static method one_break,
  // docs/physics.md "One break at a time"). The kernel gives an intact element's
  // linear response per unit load factor: its strain eps1 (BondTable::strain)
  // and end rotations phi_i1, phi_j1 relative to the chord (0 without
  // rotations); at load factor λ ≥ 0 they are λ·eps1, λ·phi_i1, λ·phi_j1.
  // critical_load() returns false when this law does not check bond b of table
  // t; otherwise true with `lambda` the smallest λ ≥ 0 at which check() would
  // break it (infinity: never) and `cause` the cause check() would give there.
  // A law that implements it says so with gives_critical_loads(); one_break
  // refuses a scene with a law that does not.
  virtual bool gives_critical_loads() const { return false; }
  virtual bool critical_load(const World& world, std::uint32_t t, std::uint32_t b, double eps1, double phi_i1,
                             double phi_j1, double& lambda, BreakCause& cause) const {
    (void)world, (void)t, (void)b, (void)eps1, (void)phi_i1, (void)phi_j1, (void)lambda, (void)cause;
    return false;
  }
};

// Integrator (Wittel et al. Eqs. 8–9, Table 1 stages II and IV).
class Integrator : public Plugin {
 public:
  virtual double initial_dt() const = 0;
  // Called once, after the forces of the initial state have been evaluated.
  virtual void init(World& world) { (void)world; }
  // Whether the scheme advances θ and ω when the scene has rotations.
  virtual bool integrates_rotations() const = 0;
  virtual void predict(World& world) = 0;  // advance positions to t + dt
  virtual void correct(World& world) = 0;  // use the forces at t + dt
  // The step the integrator wants next; fixed-step schemes return world.dt.
  virtual double next_dt(const World& world) { return world.dt; }
  // Largest ω Δt for which the scheme is stable on an undamped harmonic
  // oscillator (2 for Verlet and leapfrog); the kernel compares it with the
  // scene's highest natural frequency to warn about the time step.
  virtual double stability_limit() const { return 2.0; }
  // Largest step the scheme may take (adaptive schemes: their dt_max); the
  // kernel warns when it passes the stability limit, since near equilibrium an
  // error estimate lets the step grow there.
  virtual double max_dt() const { return initial_dt(); }
  // Step rejection (adaptive schemes): when rejects_steps() is true the kernel
  // snapshots the state before each step and calls accept() right after
  // correct(). Returning false means "redo this step": the integrator has put
  // its own history back as it was before predict(); the kernel restores the
  // particles, the clock and the contact history, asks next_dt() for the
  // smaller step and runs the step again. Fracture is only checked on accepted steps.
  virtual bool rejects_steps() const { return false; }
  virtual bool accept(World& world) { (void)world; return true; }
};

// The particles a scene group selects: in the named group (if it names one) and
// within the bounds, by reference position. `where` names the scene key for the
// errors (an unknown name lists the model's groups; an empty selection is an error).
std::vector<std::uint32_t> select_members(const World& w, const GroupSelector& g, const std::string& where);

// Builds particles and candidate bonds (stage I of Wittel et al. Table 1).
struct GeneratedBond {
  std::uint32_t i, j;
  std::uint16_t family;  // index into GeneratedModel::families
  // Cross-section width h of this bond at unit thickness, when the model knows
  // it (a wood cell wall from the local density, a beam from the common side of
  // two cells); 0: the bond law's own. Either every bond of a family has one or none.
  double width = 0;
  // Inclination Θ (radians, [0, π/2)) of the element to the model plane, when the
  // model throws it in 3D (a fibre, docs/physics.md "Fibre pull-out"); the bond law
  // acts along the element's own axis. Either every bond of a family has one or
  // none (a family whose inclinations are all 0 gets none).
  double inclination = 0;
};
struct GeneratedModel {
  ParticleState particles;  // x, y, radius, mass filled in
  std::vector<std::string> families;
  std::vector<GeneratedBond> bonds;
  double section_x = 1.0, section_y = 1.0;  // see World
  // Names of the bits of ParticleState::group (at most 32), see World::group_names.
  std::vector<std::string> group_names;
};
class Generator : public Plugin {
 public:
  virtual void generate(std::uint64_t seed, GeneratedModel& model) = 0;
  // How large the model will be, from the parameters alone (within a factor
  // of about 2), so that the kernel refuses a scene too large for the machine
  // before generate() allocates anything; zeros: unknown.
  struct Size {
    double particles = 0, bonds = 0, vertices = 0;  // vertices: of polygon particles
  };
  virtual Size estimate() const { return {}; }
};

// Adds forces that are not bonds or contacts: damping, gravity.
class ForceField : public Plugin {
 public:
  virtual void init(World& world) { (void)world; }
  virtual void add_forces(World& world) = 0;
};

// Loads a group of particles: prescribes the motion of some of its components
// (stage II.4, boundary conditions) and/or applies forces (stage III).
class Loading : public Plugin {
 public:
  // Selects the particles; called once on the built world.
  virtual void init(World& world) = 0;
  // True if apply() prescribes motion; such loadings run in stage II.4.
  virtual bool prescribes_motion() const { return true; }
  // Sets position and velocity of the prescribed components at time t.
  virtual void apply(World& world, double t) { (void)world; (void)t; }
  // True if add_forces() applies loads; such loadings run in stage III.
  virtual bool adds_forces() const { return false; }
  // Adds external forces and moments at time t (after the bonds).
  virtual void add_forces(World& world, double t) { (void)world; (void)t; }
  // Time from which the loading no longer changes (end of its ramp; 0 for a
  // clamp; infinity for a constant-rate motion). Static equilibrium is only
  // declared after every loading is steady.
  virtual double steady_from() const { return 0.0; }
  // A loading that imposes a homogeneous strain on its group (a stretch of the
  // rails) reports it: the kernel's strain observable is then this strain at the
  // load time t, and its stress the reaction work-conjugate to it over the
  // volume (imposed_stress), instead of the two-group measurement.
  virtual bool imposes_strain() const { return false; }
  virtual double imposed_strain(double t) const { (void)t; return 0.0; }
  virtual double imposed_stress(const World& w) const { (void)w; return 0.0; }
  // Axis (0 x, 1 y) and centre of the imposed stretch: u = ε (x0 − centre).
  virtual int strain_axis() const { return 0; }
  virtual double strain_center() const { return 0.0; }
  const std::vector<std::uint32_t>& members() const { return members_; }

 protected:
  // Fills members_ with the particles whose reference position the selector
  // holds; `where` names the scene block for the error when it selects none.
  void select(const World& w, const GroupSelector& g, const std::string& where) {
    members_ = select_members(w, g, where + ".group");
  }
  std::vector<std::uint32_t> members_;
};

// Observables of the current state, computed by the kernel on observation steps.
struct Observables {
  std::vector<std::string> names;
  std::vector<double> values;
  // The value of a column, or nullptr when this run has no such column (a
  // quasi-static column in a dynamic run).
  const double* find(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return &values[k];
    return nullptr;
  }
  // The value of a column; an unknown name is an error naming it and the columns there are.
  double get(const std::string& name) const {
    if (const double* v = find(name)) return *v;
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw std::out_of_range("no observable '" + name + "'; this run has: " + known);
  }
};

// Model-specific observables (segmentation cracks, damage, ...), added as
// columns to the kernel's observables on every observation step (every
// recorded load step of a quasi-static run), so the CSV output writes them.
class Analysis : public Plugin {
 public:
  virtual void init(const World& world) { (void)world; }
  // Names of the columns this analysis adds; fixed once init() has run.
  virtual std::vector<std::string> columns() const = 0;
  // Computes the columns (out has columns().size() slots) from the state and
  // the kernel's observables of this observation (strain, stress, energies).
  virtual void evaluate(const World& world, const Observables& kernel, double* out) = 0;
  // Own output files (a per-crack table) in out_dir, when the run writes any:
  // open() before the first observation, record() on each written one with the
  // values evaluate() just produced, close() on every exit.
  virtual void open(const std::string& out_dir) { (void)out_dir; }
  // A restarted run asks every analysis and output whether it can continue its
  // files in out_dir (throw what is missing) before any file is touched: a
  // refused restart changes nothing.
  virtual void check_resume(const std::string& out_dir) const { (void)out_dir; }
  virtual void record(const World& world, const Observables& all) { (void)world; (void)all; }
  virtual void close() noexcept {}
};

struct OutputContext {
  const World& world;
  const Observables& observables;
  std::string out_dir;
  std::vector<std::string> bond_law_names;  // per bond table: its law's plugin name
  std::vector<const Wall*> walls;           // the scene's walls, in scene order
  // The time the walls and loadings see now: the clock in a dynamic run, the
  // load time of the current load step in a quasi-static one.
  std::function<double()> wall_time;
};

class Output : public Plugin {
 public:
  virtual std::int64_t every() const = 0;
  // As Analysis::check_resume: called on a restart before any file is touched.
  virtual void check_resume(const OutputContext& ctx) const { (void)ctx; }
  virtual void open(const OutputContext& ctx) { (void)ctx; }
  virtual void write(const OutputContext& ctx) = 0;
  // Called on every exit, an error included: leave complete, valid files.
  virtual void close(const OutputContext& ctx) noexcept { (void)ctx; }
};

namespace family {
inline constexpr const char* bond = "bond";
inline constexpr const char* contact = "contact";
inline constexpr const char* fracture = "fracture";
inline constexpr const char* integrator = "integrator";
inline constexpr const char* generator = "generator";
inline constexpr const char* loading = "loading";
inline constexpr const char* damping = "damping";
inline constexpr const char* output = "output";
inline constexpr const char* wall = "wall";
inline constexpr const char* analysis = "analysis";
}  // namespace family

// What a plugin library exports through its one C entry point. abi_version
// comes first so the loader can read it even from a library whose later
// layout differs.
struct PluginDescriptor {
  int abi_version;
  const char* family;
  const char* name;
  const char* version;
  const char* summary;
  void (*describe)(Schema&);
  Plugin* (*create)(const Params&);
};

}  // namespace fracdem

#define FRACDEM_PLUGIN_ENTRY_NAME "fracdem_plugin_entry"

// One registration line per plugin library:
//   FRACDEM_PLUGIN(fracdem::family::bond, "central_spring", "1.0.0", CentralSpring, "…")
// CLASS needs `static void describe(fracdem::Schema&)` and a constructor from Params.
#define FRACDEM_PLUGIN(FAMILY, NAME, VERSION, CLASS, SUMMARY)                                  \
  extern "C" __attribute__((visibility("default"))) const ::fracdem::PluginDescriptor*         \
  fracdem_plugin_entry() {                                                                     \
    static const ::fracdem::PluginDescriptor d{                                                \
        ::fracdem::kAbiVersion, FAMILY, NAME, VERSION, SUMMARY, &CLASS::describe,              \
        [](const ::fracdem::Params& p) -> ::fracdem::Plugin* { return new CLASS(p); }};        \
    return &d;                                                                                 \
  }
