// Prints the cells of one radial file across a year ring as CSV, for the profile
// plots of docs/models/wood.md (scripts/study_wood.py): the same layout and wall
// widths the wood generator builds (ring_layout.hpp, cell_wall.hpp), with the
// constitutive scene's table and Eq. 13's constants.
//   wood_ring_profile [cell_angle_deg]   (default 8)

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cell_wall.hpp"
#include "ring_layout.hpp"

int main(int argc, char** argv) {
  namespace wood = fracdem::wood;
  const double theta = (argc > 1 ? std::atof(argv[1]) : 8.0) * 3.14159265358979323846 / 180.0;
  const double l_T = 30e-6, rho_c = 1500, s = 0.5 * l_T * std::tan(theta);
  wood::SizeTable table;
  table.x = {0.0, 0.03, 0.15, 0.3, 0.5, 1.0};
  table.size = {20e-6, 12e-6, 15e-6, 28e-6, 35e-6, 38e-6};
  const wood::RingDensity rho;
  const auto ring = wood::make_ring(table, 40);
  std::printf("x,l_R,density,solid_fraction,wall_width,ring_width\n");
  for (std::size_t q = 0; q + 2 <= ring.halves(); q += 2) {  // the cells of a file aligned with the ring
    const double x0 = ring.boundary[q], x1 = ring.boundary[q + 1], x2 = ring.boundary[q + 2];
    const double x = 0.5 * (x0 + x2) / ring.width, f = rho(x) / rho_c;
    const double t = wood::wall_width(wood::FileCell{l_T, x1 - x0, x2 - x1, s}.shape(), f);
    std::printf("%.6f,%.6g,%.6g,%.6g,%.6g,%.6g\n", x, x2 - x0, rho(x), f, t, ring.width);
  }
}
