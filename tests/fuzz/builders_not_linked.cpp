// The scene fuzz target links the scene parser and the column kinds' closed forms, which
// validation reads, but not the builders the kinds' tables point to: those pull in the step
// kernels (GCC vector builtins, not clang's). Parsing never builds a column, so reaching one of
// these is itself a bug the fuzzer should report.
#include <stdexcept>

#include "builder/defects.hpp"
#include "builder/ground_state.hpp"

namespace gp {

namespace {
[[noreturn]] void not_in_the_parser(const char* what) {
  throw std::logic_error(std::string("fuzz_scene: the scene parser called the builder ") + what);
}
}  // namespace

ColumnModel build_chain_1d(const Scene&, const std::vector<double>&) { not_in_the_parser("build_chain_1d"); }
ColumnModel build_lattice_2d(const Scene&) { not_in_the_parser("build_lattice_2d"); }
ColumnModel build_layerwise(const Scene&, const std::vector<double>&, const std::vector<int>&) {
  not_in_the_parser("build_layerwise");
}
void fill_static_forces(ColumnModel&) { not_in_the_parser("fill_static_forces"); }

}  // namespace gp
