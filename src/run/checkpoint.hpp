// A checkpoint: everything a Simulation needs to continue a run and end with
// bit-identical results — the dynamic state (time, step, u, v, a, Gear's b,
// active_from) and the observers' memory (front track, the tracker's current
// front row and deepest depth, energy samples, running statistics, and the
// samples of the grain recorders the scene asked for).
//
// The model (ground state, dt) is not stored: it is rebuilt from the scene,
// and model_hash proves the rebuilt column is the one the checkpoint belongs
// to (a different build or version of grainpulse could differ in the last bit).
#pragma once

#include <cstdint>
#include <vector>

#include "model/column.hpp"
#include "run/simulation.hpp"

namespace gp {

struct Checkpoint {
  ColumnState state;
  std::vector<FrontSample> front_track;
  int front_row = 0;     // the tracker's search centre
  double deepest = 0.0;  // deepest front depth seen so far
  double edge_noise = 0.0;  // the leading edge's last measured noise floor (observers/pulse_tracker.hpp)
  std::vector<EnergySample> energies;
  SimulationStats stats;
  // The grain recorders' samples so far (analysis.spectra_depths, analysis.ke_profile_times; empty when not asked).
  std::vector<VelocityTrace> velocity_traces;
  std::vector<KineticProfile> kinetic_profiles;
  std::uint64_t model_hash = 0;     // model_hash() of the column it belongs to
  std::uint64_t state_hash = 0;     // gp::state_hash(state): detects a torn or corrupt copy
  std::uint64_t observer_hash = 0;  // observer_hash(front_track, energies, recorders), likewise
};

// FNV-1a over the ground state (positions, overlaps, static forces, masses) and dt.
std::uint64_t model_hash(const ColumnModel& m, double dt);
// FNV-1a over the bits of the front track, energy samples and recorder samples (recorders that
// were not asked for add nothing, so checkpoints without them keep the hash they always had).
std::uint64_t observer_hash(const std::vector<FrontSample>& track, const std::vector<EnergySample>& energies,
                            const std::vector<VelocityTrace>& traces = {}, const std::vector<KineticProfile>& profiles = {});
std::uint64_t observer_hash(const Checkpoint& c);

// Throws std::runtime_error naming what is inconsistent (sizes, hashes) for a checkpoint
// read back from a file; the model is the rebuilt column it must fit.
void check_checkpoint_fits(const Checkpoint& c, const ColumnModel& m, double dt, Method method);

}  // namespace gp
