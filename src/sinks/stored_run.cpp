#include "sinks/stored_run.hpp"

#include <fmt/format.h>

#include "sinks/h5md_writer.hpp"

namespace gp {

StoredRun::StoredRun(const std::string& run_file, const std::vector<std::string>& overrides)
    : file_(run_file), scene_(parse_scene(file_.scene_text(), run_file + ":/parameters@scene", overrides)) {
  sim_ = std::make_unique<Simulation>(scene_);
  const ColumnModel& m = sim_->model();
  if (m.grain_count() != file_.grains() || m.dimension != file_.dimension())
    throw RunFileError(fmt::format("{}: stored snapshots do not match the column its scene builds", run_file));
  state_ = make_rest_state(m);
}

const ColumnState& StoredRun::read_state(std::size_t k) {
  file_.read_snapshot(k, state_.time, state_.step, position_, velocity_);
  unpack_components(model(), position_, velocity_, state_);
  return state_;
}

ColumnSnapshot StoredRun::read_snapshot(std::size_t k, bool with_forces) {
  ColumnSnapshot snap = make_snapshot(model(), read_state(k), with_forces);
  snap.pristine_mass = scene_.physics.mass;
  return snap;
}

}  // namespace gp
