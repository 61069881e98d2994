// Which program wrote an output: the release version and the source commit it was built from.
// `grainpulse --version`, summary.json and run.h5 all read these, so a result names its code.
#pragma once

namespace gp {

const char* program_version();  // e.g. "0.1.0"
const char* program_commit();   // `git describe --always --dirty` at build time, e.g. "3a9dfe9c0a1b-dirty"

}  // namespace gp
