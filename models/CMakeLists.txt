# Generators, loading devices and analyses of the material models.
fracdem_add_plugin(triangular_lattice generator SOURCES triangular_lattice/triangular_lattice.cpp)
