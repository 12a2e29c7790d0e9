#pragma once
// The datasets of one VTK frame, built from the world (docs/paraview.md lists
// every array). One function per part of scene.pvd: particles, bonds,
// polygons, breaks, walls. Array names are the same in every part that has
// them (a 3-vector `force` on particles and walls, the bonds' scalar
// `axial_force`), so ParaView never sees one name with two component counts,
// and a part has only the arrays its laws give (no beam columns of zeros in a
// spring lattice).

#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/plugin.hpp"

namespace fracdem::vtk_frames {

// Where a frame stands, written as FieldData into every file of the frame so
// a file opened alone knows its time: TimeValue (the .pvd time axis), time,
// step, and in a quasi-static run load_step; strain where the run measures one.
struct FrameClock {
  double time_value = 0, time = 0;
  std::int64_t step = 0;
  const double* load_step = nullptr;
  const double* strain = nullptr;
};
void add_clock(vtkPolyData* pd, const FrameClock& clock);

// The particles' centres as points (shared by the bond frame's lines).
vtkSmartPointer<vtkPoints> particle_points(const ParticleState& P);

// One vertex per particle: id, radius, displacement, velocity, force,
// rotation and angular_velocity (with rotations), coordination (intact bonds),
// group (bit mask) and group_<name> (0/1) per named group, vertices (polygon scenes).
vtkSmartPointer<vtkPolyData> particles(const World& w, vtkPoints* points);

// One line per bond between the particles' current positions: id, bond_law
// (index into the FieldData bond_law_names), strain, axial_force, and, where a
// law has them, the beam's shear_force, moment_i, moment_j, rotation_i,
// rotation_j. Broken bonds only with `with_broken` (then with broken and break_cause).
vtkSmartPointer<vtkPolyData> bonds(const World& w, vtkPoints* points, const std::vector<std::string>& law_names,
                                   bool with_broken);

// One polygon cell per polygon particle at its current position and angle,
// with the particle's values as cell data.
vtkSmartPointer<vtkPolyData> polygons(const ParticleState& P);

// Every break so far as a vertex at the bond's midpoint when it broke: id (the
// element), step, time, strain (the specimen's), break_cause, bond_law,
// bond_strain and axial_force (the element's at the break).
vtkSmartPointer<vtkPolyData> breaks(const World& w, const std::vector<std::string>& law_names);

// Each wall's surface at time t as a polyline: wall (its index), force (on the wall).
vtkSmartPointer<vtkPolyData> walls(const std::vector<const Wall*>& walls, double t, const Box2& view);

// The particles' bounding box (disks with their radius) grown by a tenth of
// its larger side: the region an unbounded wall is drawn across.
Box2 view_box(const ParticleState& P);

}  // namespace fracdem::vtk_frames
