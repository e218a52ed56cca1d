#include "config/overrides.hpp"

#include "common/input_error.hpp"
#include "config/yaml_reader.hpp"

namespace pab::config {

Override parseOverride(const std::string& assignment) {
  const std::string source = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({source, 0, 0}, "expected --set key.path=value");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value = parseYaml(assignment.substr(eq + 1), source);
  // parseYaml turns an empty document into an empty map; here it means null.
  if (eq + 1 == assignment.size()) value = YAML::Node(YAML::NodeType::Null);

  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (parts.back().empty()) throw InputError({source, 0, 0}, "empty key in '" + key + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node layer = value;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[*it] = layer;
    layer = parent;
  }
  return {assignment, layer};
}

}  // namespace pab::config
