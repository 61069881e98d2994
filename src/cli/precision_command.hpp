// `grainpulse precision SCENE --out DIR`: the work–precision study (study/precision.hpp).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "study/precision.hpp"

namespace gp {

struct PrecisionCliOptions {
  PrecisionOptions study;
  std::string out_dir = "precision";
  std::vector<std::string> methods;
  bool quiet = false;
};

CLI::App* add_precision_command(CLI::App& app, PrecisionCliOptions& opt);
int precision_command(PrecisionCliOptions& opt);

}  // namespace gp
