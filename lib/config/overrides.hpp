#pragma once
// Command-line overrides: `--set planner.kappa=[0.1,0.1]` becomes the YAML
// mapping {planner: {kappa: [0.1, 0.1]}}, applied as one more layer by the
// same reader as the files, so it is validated exactly like them.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace pab::config {

struct Override {
  std::string text;  // as typed, for messages: "planner.kappa=[0.1,0.1]"
  YAML::Node layer;  // nested mapping naming one key
};

// Throws InputError (file "--set") for a missing '=', an empty key, a missing
// value (nothing after '='; `~` unsets) or a value that is not valid YAML.
Override parseOverride(const std::string& assignment);

}  // namespace pab::config
