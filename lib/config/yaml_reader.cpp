#include "config/yaml_reader.hpp"

#include <set>

namespace pab::config {

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    YAML::Node node = YAML::Load(text);
    if (!node.IsDefined() || node.IsNull()) return YAML::Node(YAML::NodeType::Map);
    return node;
  } catch (const YAML::ParserException& e) {
    // yaml-cpp marks are 0-based; what() already says "yaml-cpp: error at line..."
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
}

void YamlReader::rejectUnknownKeys() const {
  std::set<std::string> seen;
  for (auto it = level_.mapping->begin(); it != level_.mapping->end(); ++it) {
    // A copy: yaml-cpp's iterator yields a temporary pair (a reference would dangle).
    const YAML::Node key = it->first;
    const std::string where = level_.prefix.empty() ? "" : " in '" + level_.prefix + "'";
    const ReadContext ctx{file_, level_.prefix};
    if (!key.IsScalar()) throwAt(ctx, key, "keys must be plain names" + where);
    const std::string name = key.Scalar();
    if (!seen.insert(name).second) throwAt(ctx, key, "duplicate key '" + name + "'" + where);
    bool known = false;
    for (const auto& n : level_.names) known = known || n == name;
    if (!known) throwAt(ctx, key, "unknown key '" + name + "'" + where + suggestionSuffix(name, level_.names));
  }
}

}  // namespace pab::config
