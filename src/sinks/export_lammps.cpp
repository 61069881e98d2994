#include <fmt/format.h>

#include "sinks/export_formats.hpp"

namespace gp {

// Box bounds: pp where the column is periodic, ff where it is open; an open component the column
// does not move in (x in 1D, y below 3D) spans one grain around 0.
std::string lammps_dump_frame(const ExportFrame& f) {
  const double h = 0.5 * f.r_c;
  std::string out = fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", f.step, f.grains());
  out += fmt::format("ITEM: BOX BOUNDS {} {} ff\n", f.dimension >= 2 ? "pp" : "ff", f.dimension >= 3 ? "pp" : "ff");
  out += f.dimension >= 2 ? fmt::format("0 {:.17g}\n", f.box_x) : fmt::format("{:.17g} {:.17g}\n", -h, h);
  out += f.dimension >= 3 ? fmt::format("0 {:.17g}\n", f.box_y) : fmt::format("{:.17g} {:.17g}\n", -h, h);
  out += fmt::format("{:.17g} {:.17g}\n", f.z_lo, f.z_hi);
  out += "ITEM: ATOMS id type x y z vx vy vz ke fx fy fz mass\n";
  for (std::size_t i = 0; i < f.grains(); ++i) {
    const auto &p = f.position[i], &v = f.velocity[i], &fc = f.contact_force[i];
    out += fmt::format("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                       f.id[i], f.fixed[i] ? 2 : 1, p[0], p[1], p[2], v[0], v[1], v[2], f.kinetic_energy[i], fc[0], fc[1],
                       fc[2], f.mass[i]);
  }
  return out;
}

}  // namespace gp
