#pragma once
// Sections of an experiment that a backend never reads (backend sim: lip,
// noise, hardware): a value given there would change nothing, so it is an
// error at its key rather than a run as if it were absent. Values equal to
// the defaults are fine: a fully resolved experiment (`pab show`'s) writes
// every section.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.hpp"

namespace pab::runner {

struct UnreadSection {
  std::string name;           // "lip"
  std::string yaml;           // the experiment's, config::toYaml(e.lip, false)
  std::string default_yaml;   // the same section with nothing given
};

// Throws InputError at the first key of a section that differs from its
// default: "backend <backend> does not read <key> (section <name> is backend
// <owner>'s)".
void rejectUnreadSections(std::string_view backend, const std::vector<UnreadSection>& sections,
                          const std::map<std::string, SourceLocation>& origins);

}  // namespace pab::runner
