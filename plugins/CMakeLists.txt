fracdem_add_plugin(central_spring bond SOURCES bond/central_spring/central_spring.cpp)
fracdem_add_plugin(strain_rotation fracture SOURCES fracture/strain_rotation/strain_rotation.cpp)
fracdem_add_plugin(wood_peeling_wall fracture SOURCES fracture/wood_peeling_wall/wood_peeling_wall.cpp)
fracdem_add_plugin(energy_threshold fracture SOURCES fracture/energy_threshold/energy_threshold.cpp)
fracdem_add_plugin(velocity_verlet integrator SOURCES integrator/velocity_verlet/velocity_verlet.cpp)
fracdem_add_plugin(gear5 integrator SOURCES integrator/gear5/gear5.cpp)
fracdem_add_plugin(leapfrog integrator SOURCES integrator/leapfrog/leapfrog.cpp)
fracdem_add_plugin(csv output SOURCES output/csv/csv_output.cpp)

# Only this plugin links VTK: a scene without VTK output never loads it.
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
fracdem_add_plugin(vtk output SOURCES output/vtk/vtk_output.cpp output/vtk/vtk_frames.cpp
  LIBRARIES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
fracdem_add_plugin(timoshenko_beam bond SOURCES bond/timoshenko_beam/timoshenko_beam.cpp)
fracdem_add_plugin(hertz_disk contact SOURCES contact/hertz_disk/hertz_disk.cpp)
fracdem_add_plugin(polygon_overlap contact SOURCES contact/polygon_overlap/polygon_overlap.cpp)
fracdem_add_plugin(fiber_pullout bond SOURCES bond/fiber_pullout/fiber_pullout.cpp)
