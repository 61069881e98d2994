#include "run/program_version.hpp"

#include "generated/program_version_info.hpp"

namespace gp {

const char* program_version() { return GRAINPULSE_VERSION; }
const char* program_commit() { return GRAINPULSE_COMMIT; }

}  // namespace gp
