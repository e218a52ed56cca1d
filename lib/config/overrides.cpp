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
  // ~ or null unsets a key (experiments/README.md). Nothing after '=' is more
  // likely a value lost on the way (an unset shell variable) than a wish to
  // unset, and for a section it would silently change nothing: refuse it.
  const std::string text = assignment.substr(eq + 1);
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw InputError({source, 0, 0}, "no value after '=' in '" + assignment + "' (write " + key +
                                         "=~ to unset the key)");
  const YAML::Node value = parseYamlValue(text, source);

  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (parts.back().empty()) throw InputError({source, 0, 0}, "empty key in '" + key + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // Build {a: {b: {c: value}}} from the outside in. (Never assign one Node to
  // another: yaml-cpp rebinds the shared node in place.)
  YAML::Node layer(YAML::NodeType::Map);
  std::vector<YAML::Node> chain{layer};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child(YAML::NodeType::Map);
    chain.back().force_insert(parts[i], child);
    chain.push_back(child);
  }
  chain.back().force_insert(parts.back(), value);
  return {assignment, layer};
}

}  // namespace pab::config
