#pragma once
// Whether a name on the command line or in a file names a file rather than
// an embedded experiment, robot or sweep: it has a '/' or ends in .yaml/.yml.

#include <string_view>

namespace pab::runner {

inline bool namesAFile(std::string_view name) {
  return name.find('/') != std::string_view::npos || name.ends_with(".yaml") || name.ends_with(".yml");
}

}  // namespace pab::runner
