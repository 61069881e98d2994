// A thermal harmonic chain, integrated independently of the column code: the
// reference for Eq. (16). N equal masses on a ring with springs k = m ω0²,
// started with Gaussian velocities (unit variance) at zero displacement; the
// velocity power spectrum of any one mass is then the chain's density of
// states, 1/sqrt(4ω0² − ω²) on 0 < ω < 2ω0 (velocity autocorrelation J0(2ω0 t)).
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/spectrum.hpp"

namespace gp {

// Unit-area power spectrum averaged over `probes` masses spread along the ring.
PowerSpectrum thermal_harmonic_chain_spectrum(double omega0, int grains = 1024, int probes = 32, double duration = 800.0,
                                              std::uint64_t seed = 7);

}  // namespace gp
