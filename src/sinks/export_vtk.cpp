#include <array>
#include <vector>

#include <fmt/format.h>

#include "sinks/export_formats.hpp"
#include "sinks/units.hpp"

namespace gp {

namespace {

std::string header(const ExportFrame& f, const char* what) {
  return fmt::format("# vtk DataFile Version 3.0\ngrainpulse {} t = {:.17g} {} (step {}); length {}, energy {}, force {}\n"
                     "ASCII\nDATASET POLYDATA\n",
                     what, f.time, units::kTime, f.step, units::kLength, units::kEnergy, units::kForce);
}

std::string triples(const std::vector<std::array<double, 3>>& v) {
  std::string out;
  for (const auto& x : v) out += fmt::format("{:.17g} {:.17g} {:.17g}\n", x[0], x[1], x[2]);
  return out;
}
std::string points(const std::vector<std::array<double, 3>>& v) {
  return fmt::format("POINTS {} double\n", v.size()) + triples(v);
}
std::string vectors(const char* name, const std::vector<std::array<double, 3>>& v) {
  return fmt::format("VECTORS {} double\n", name) + triples(v);
}

template <class T>
std::string scalars(const char* name, const char* type, const std::vector<T>& v) {
  std::string out = fmt::format("SCALARS {} {} 1\nLOOKUP_TABLE default\n", name, type);
  for (const auto& x : v) out += fmt::format("{:.17g}\n", double(x));
  return out;
}

}  // namespace

std::string vtk_grains(const ExportFrame& f) {
  const std::size_t n = f.grains();
  std::string out = header(f, "grains") + points(f.position);
  out += fmt::format("VERTICES {} {}\n", n, 2 * n);
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("1 {}\n", i);
  out += fmt::format("POINT_DATA {}\n", n);
  out += vectors("velocity", f.velocity) + scalars("kinetic_energy", "double", f.kinetic_energy) +
         vectors("contact_force", f.contact_force) + scalars("mass", "double", f.mass) + scalars("id", "long", f.id);
  return out;
}

std::string vtk_force_chains(const ExportFrame& f) {
  const std::size_t c = f.contacts();
  std::vector<std::array<double, 3>> ends;
  for (std::size_t k = 0; k < c; ++k) ends.push_back(f.end_a[k]), ends.push_back(f.end_b[k]);
  std::string out = header(f, "force chains") + points(ends);
  out += fmt::format("LINES {} {}\n", c, 3 * c);
  for (std::size_t k = 0; k < c; ++k) out += fmt::format("2 {} {}\n", 2 * k, 2 * k + 1);
  out += fmt::format("CELL_DATA {}\n", c) + scalars("force", "double", f.force) +
         scalars("force_dynamic", "double", f.force_dynamic);
  return out;
}

}  // namespace gp
