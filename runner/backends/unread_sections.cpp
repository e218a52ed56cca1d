#include "backends/unread_sections.hpp"

#include <optional>

#include <yaml-cpp/yaml.h>

#include "backends/sim_backend_config.hpp"  // originOf

namespace pab::runner {

namespace {

// The dotted path of the first leaf where two YAML documents of one schema
// differ, if any.
std::optional<std::string> firstDifference(const YAML::Node& a, const YAML::Node& b, const std::string& path) {
  if (a.IsMap() && b.IsMap()) {
    for (const auto& entry : a) {
      const std::string key = entry.first.as<std::string>();
      const std::string at = path.empty() ? key : path + "." + key;
      const YAML::Node other = b[key];
      if (!other.IsDefined()) return at;
      if (auto d = firstDifference(entry.second, other, at)) return d;
    }
    return std::nullopt;
  }
  if (YAML::Dump(a) != YAML::Dump(b)) return path;
  return std::nullopt;
}

std::optional<std::string> firstDifference(const std::string& a, const std::string& b) {
  if (a == b) return std::nullopt;
  // The texts differ: some leaf does, or (a key only b has) the section does.
  return firstDifference(YAML::Load(a), YAML::Load(b), "").value_or("");
}

// The backend a section belongs to: noise is the LIP's (its delta and eta).
std::string ownerOf(const std::string& section) { return section == "noise" ? "lip" : section; }

}  // namespace

void rejectUnreadSections(std::string_view backend, const std::vector<UnreadSection>& sections,
                          const std::map<std::string, SourceLocation>& origins) {
  for (const UnreadSection& section : sections) {
    const auto differs = firstDifference(section.yaml, section.default_yaml);
    if (!differs) continue;
    const std::string key = differs->empty() ? section.name : section.name + "." + *differs;
    throw InputError(originOf(origins, key, originOf(origins, section.name, {})),
                     "backend " + std::string(backend) + " does not read " + key + " (section " + section.name +
                         " is backend " + ownerOf(section.name) + "'s)");
  }
}

}  // namespace pab::runner
