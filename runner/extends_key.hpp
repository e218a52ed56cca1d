#pragma once
// The `extends` key experiment files and robot files share: a file names the
// one it builds on, and its own keys are read over that one's.

#include <optional>
#include <string>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "common/input_error.hpp"

namespace pab::runner {

struct ExtendsKey {
  std::string parent;    // as written: a name or a path
  SourceLocation where;  // of its value, for errors about the parent
};

// `doc` without its `extends` key; the key's value goes to `extends` (left
// empty when there is none). `what` names the document in the error for one
// that is not a mapping ("an experiment", "a robot file").
YAML::Node splitExtends(const YAML::Node& doc, const std::string& label, const std::string& what,
                        std::optional<ExtendsKey>& extends);

}  // namespace pab::runner
