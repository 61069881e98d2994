#include <fmt/format.h>

#include "sinks/export_formats.hpp"
#include "sinks/units.hpp"

namespace gp {

// Lattice sides: the periodic box across the column, and where a component is open (z; x and y in
// 1D, y in 2D) a side spanning the grains, so the cell ASE draws is around them; pbc says which is which.
std::string extxyz_frame(const ExportFrame& f) {
  const double sx = f.dimension >= 2 ? f.box_x : f.r_c, sy = f.dimension >= 3 ? f.box_y : f.r_c;
  std::string out = fmt::format("{}\n", f.grains());
  out += fmt::format(
      "Lattice=\"{:.17g} 0 0 0 {:.17g} 0 0 0 {:.17g}\" Properties=species:S:1:pos:R:3:velocities:R:3:mass:R:1:"
      "kinetic_energy:R:1:contact_force:R:3:id:I:1:fixed:I:1 pbc=\"{} {} F\" time={:.17g} step={} "
      "units=\"length {}, time {}, mass {}, energy {}, force {}\"\n",
      sx, sy, f.z_hi, f.dimension >= 2 ? "T" : "F", f.dimension >= 3 ? "T" : "F", f.time, f.step, units::kLength,
      units::kTime, units::kMass, units::kEnergy, units::kForce);
  for (std::size_t i = 0; i < f.grains(); ++i) {
    const auto &p = f.position[i], &v = f.velocity[i], &fc = f.contact_force[i];
    out += fmt::format("X {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {} {}\n",
                       p[0], p[1], p[2], v[0], v[1], v[2], f.mass[i], f.kinetic_energy[i], fc[0], fc[1], fc[2], f.id[i],
                       int(f.fixed[i]));
  }
  return out;
}

}  // namespace gp
