// One change to a scenario file made outside it: a `--set KEY=VALUE` of the command line, or a
// value a study gives a run (docs/studies.md). The loader applies it to the file's YAML before the
// grammar reads it, so an override is validated exactly like the file.
#pragma once

#include <string>

namespace jamsim {

struct Override {
  std::string key;     // a dotted key path as docs/scenario.md writes it: "attacker.period"
  std::string value;   // YAML text of the value: "3", "[1, 3, 4]", "{kappa: 2, rho: 1}"
  std::string origin;  // where it was written, the location of every error about it:
                       // "--set attacker.period=0", or "studies/grid.yaml:5:20"
};

}  // namespace jamsim
