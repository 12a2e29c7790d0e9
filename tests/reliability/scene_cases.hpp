#pragma once
// The repository scenes the reliability tests run, shrunk by --set to seconds:
// spring and beam lattices, the cantilever, an impact, Hertz disks, polygons,
// fibre pull-out, HPFRCC bending, and quasi-statically HPFRCC tension, the
// transverse ply and wood RT. test_restart restarts each from a checkpoint,
// test_threads runs each on one and on two threads; both demand the same files.

#include <string>
#include <vector>

namespace fracdem::test {

struct SceneCase {
  const char* name;
  const char* scene;  // under scenes/
  std::vector<std::string> sets;
  int every;          // checkpoint every (load) steps (test_restart)
  long stop_early;    // stop.max_steps of the run stopped early (test_restart)
};

// Small sizes: each case runs three times in a few seconds. stop_early falls
// between checkpoints, so the early run writes rows and a frame the restart removes.
inline const SceneCase kSceneCases[] = {
    {"lattice", "lattice_tension.yaml", {"model.nx=30", "model.ny=12", "loading[1].group.x_above=28.75", "stop.max_steps=1500"}, 200, 730},
    {"beam_lattice", "beam_lattice_tension.yaml", {"model.nx=20", "model.ny=8", "loading[1].group.x_above=18.5", "stop.max_steps=1500"}, 200, 730},
    {"beam_cantilever", "beam_cantilever.yaml", {"stop.max_steps=3000"}, 400, 1330},
    {"lattice_impact", "lattice_impact.yaml", {"model.nx=24", "model.ny=10", "stop.max_time=4"}, 50, 130},
    {"disks_hertz", "disks_settling.yaml", {"model.nx=15", "model.ny=10", "loading[1].group.x_above=0.15", "stop.max_time=0.3"}, 500, 1730},
    {"polygons", "polygons_settling.yaml", {"model.nx=8", "model.ny=6", "stop.max_time=0.1"}, 400, 1130},
    {"fiber_pullout", "fiber_pullout.yaml", {"stop.max_time=0.004"}, 800, 2130},
    {"hpfrcc_bending", "hpfrcc_bending.yaml", {"stop.max_time=0.003"}, 300, 1030},
    {"hpfrcc_tension_qs", "hpfrcc_tension.yaml", {"model.nx=30", "model.ny=10", "loading[1].group.x_above=26.0e-3", "stop.max_steps=16000"}, 1, 9500},
    {"transverse_ply_qs", "transverse_ply_small.yaml", {"model.nx=30", "model.ny=4", "stop.max_steps=6000"}, 5, 2500},
    // The exact one_break driver (no contacts): checkpoints count events.
    {"transverse_ply_one_break", "transverse_ply_small.yaml", {"model.nx=30", "model.ny=4", "contacts=[]",
                                  "quasi_static.method=one_break", "stop.max_steps=40"}, 5, 23},
    // FIRE relaxation: stop_early falls in the middle of a load step, whose
    // minimiser state (time step, mixing, counters) the checkpoint carries.
    {"transverse_ply_fire", "transverse_ply_small.yaml", {"model.nx=30", "model.ny=4", "quasi_static.relaxation=fire", "quasi_static.predictor=proportional",
                             "stop.max_steps=6000"}, 5, 2510},
    {"wood_rt_qs", "wood_rt.yaml", {"model.width=0.35e-3", "model.height=0.35e-3", "model.notch_depth=0.1e-3",
                                    "stop.max_steps=20000"}, 1, 12500},
};

}  // namespace fracdem::test
