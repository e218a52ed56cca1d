#include "extends_key.hpp"

#include "config/yaml_reader.hpp"

namespace pab::runner {

YAML::Node splitExtends(const YAML::Node& doc, const std::string& label, const std::string& what,
                        std::optional<ExtendsKey>& extends) {
  if (!doc.IsMap()) {
    const std::string path = "the document";
    config::throwAt({label, path}, doc, what + " is a mapping of keys, got " + config::nodeKind(doc));
  }
  YAML::Node rest(YAML::NodeType::Map);
  bool seen = false;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == "extends") {
      // A second `extends` would otherwise replace the first silently; the
      // reader rejects every other duplicate key the same way.
      if (seen) throw InputError(config::locate(label, it->first), "duplicate key 'extends'");
      seen = true;
      const std::string path = "extends";
      const config::ReadContext ctx{label, path};
      extends = ExtendsKey{config::readString(ctx, it->second), config::locate(label, it->second)};
    } else {
      rest.force_insert(it->first, it->second);
    }
  }
  return rest;
}

}  // namespace pab::runner
