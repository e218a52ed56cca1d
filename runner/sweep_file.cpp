#include "sweep_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/input_error.hpp"
#include "config/did_you_mean.hpp"
#include "config/value_codec.hpp"
#include "config/yaml_reader.hpp"
#include "embedded_files.hpp"
#include "file_name.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kKeys{"description", "experiment", "vary", "vary_robot", "set", "metrics"};

const YAML::Node& requireMap(const YAML::Node& node, const std::string& label, const std::string& key) {
  if (!node.IsMap())
    throw InputError(config::locate(label, node), key + ": expected a mapping of keys to values, got " +
                                                      config::nodeKind(node));
  return node;
}

std::string scalarKey(const YAML::Node& key, const std::string& label) {
  if (!key.IsScalar()) throw InputError(config::locate(label, key), "expected a key, got " + config::nodeKind(key));
  return key.Scalar();
}

// A key given twice in mapping `where`, at the second (yaml-cpp keeps both,
// and reading them in turn would let one silently win), as an experiment
// file's duplicate keys are reported.
void rejectDuplicateKeys(const YAML::Node& mapping, const std::string& label, const std::string& where) {
  std::map<std::string, int> seen;  // key: its first line
  for (const auto& entry : mapping) {
    const std::string key = scalarKey(entry.first, label);
    const SourceLocation at = config::locate(label, entry.first);
    if (const auto [first, inserted] = seen.emplace(key, at.line); !inserted)
      throw InputError(at, "duplicate key '" + key + "' in '" + where + "' (first at line " +
                               std::to_string(first->second) + ")");
  }
}

// `set:` entries that name one key twice in two spellings (`noise.eta_max: 1`
// beside `noise: {eta_max: 2}`): the later would silently win.
void rejectKeysSetTwice(const YAML::Node& set, const std::string& label) {
  struct Entry {
    std::string key;
    int line;
    YAML::Node value;
  };
  std::vector<Entry> earlier;
  for (const auto& entry : set) {
    const std::string key = scalarKey(entry.first, label);
    for (const Entry& other : earlier) {
      const bool in_other = keyBelow(key, other.key) && mappingNames(other.value, key.substr(other.key.size() + 1));
      const bool holds_other = keyBelow(other.key, key) && mappingNames(entry.second, other.key.substr(key.size() + 1));
      const std::string line = std::to_string(other.line);
      if (in_other)
        throw InputError(config::locate(label, entry.first), "duplicate key '" + key + "' in 'set' (also at line " +
                                                                 line + ", inside '" + other.key + "')");
      if (holds_other)
        throw InputError(config::locate(label, entry.first), "duplicate key '" + other.key +
                                                                 "' in 'set' (here inside '" + key + "'; also at line " +
                                                                 line + ")");
    }
    earlier.push_back({key, config::locate(label, entry.first).line, entry.second});
  }
}

}  // namespace

SweepFile readSweepFile(const std::string& text, const std::string& label, const std::string& name,
                        const std::string& directory) {
  const YAML::Node doc = config::parseYaml(text, label);
  if (!doc.IsMap()) throw InputError({label, 1, 1}, "a sweep file is a mapping, got " + config::nodeKind(doc));
  SweepFile file;
  file.name = name;
  std::map<std::string, int> seen;  // key: its first line (a lookup below takes the first)
  for (const auto& entry : doc) {
    const std::string key = scalarKey(entry.first, label);
    const SourceLocation at = config::locate(label, entry.first);
    if (const auto [first, inserted] = seen.emplace(key, at.line); !inserted)
      throw InputError(at, "duplicate key '" + key + "' (first at line " + std::to_string(first->second) + ")");
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      throw InputError(config::locate(label, entry.first), "unknown key '" + key + "' in a sweep file" +
                                                               config::suggestionSuffix(key, kKeys) +
                                                               "; expected one of: " + config::joinNames(kKeys));
  }
  const auto required = [&](const char* key) {
    const YAML::Node node = doc[key];
    if (!node) throw InputError({label, 1, 1}, std::string("a sweep file needs `") + key + ":`");
    return config::readString({label, key}, node);
  };
  file.description = required("description");
  file.options.experiment = required("experiment");
  file.options.experiment_origin = config::locate(label, doc["experiment"]);
  if (namesAFile(file.options.experiment) && !directory.empty() && fs::path(file.options.experiment).is_relative())
    file.options.experiment = (fs::path(directory) / file.options.experiment).lexically_normal().string();

  std::size_t group = 0;
  for (const auto& [key, robot] : {std::pair{"vary", false}, std::pair{"vary_robot", true}}) {
    const YAML::Node axes = doc[key];
    if (!axes) continue;
    if (requireMap(axes, label, key).size() == 0)
      throw InputError(config::locate(label, axes), std::string(key) + ": names no key to sweep (KEY: [v1, v2, ...])");
    rejectDuplicateKeys(axes, label, key);
    for (const auto& entry : axes) {
      const std::string keys = scalarKey(entry.first, label);
      const std::string values = entry.second.IsScalar() ? entry.second.Scalar() : yamlFlowText(entry.second);
      try {
        for (SweepAxis& axis : parseSweepAxes(keys + "=" + values, robot, group)) {
          axis.origin = config::locate(label, entry.first);
          file.options.axes.push_back(std::move(axis));
        }
      } catch (const InputError& e) {
        // A key without a value: at the key (a null value's mark is past it).
        const YAML::Node& at = entry.second.IsNull() ? entry.first : entry.second;
        throw InputError(config::locate(label, at), std::string(key) + "." + keys + ": " + e.reason());
      }
      ++group;
    }
  }
  if (const YAML::Node set = doc["set"]) {
    rejectDuplicateKeys(requireMap(set, label, "set"), label, "set");
    rejectKeysSetTwice(set, label);
    for (const auto& entry : set) {
      const std::string override_text = scalarKey(entry.first, label) + "=" + yamlFlowText(entry.second);
      file.options.overrides.push_back(override_text);
      file.options.override_origins[override_text] = config::locate(label, entry.first);
    }
  }
  if (const YAML::Node metrics = doc["metrics"]) {
    if (!metrics.IsSequence())
      throw InputError(config::locate(label, metrics), "metrics: expected a list of metric names, got " +
                                                           config::nodeKind(metrics));
    for (const YAML::Node& m : metrics) {
      file.options.metrics.push_back(config::readString({label, "metrics"}, m));
      file.options.metric_origins.push_back(config::locate(label, m));
    }
  }
  return file;
}

std::optional<SweepFile> findSweepFile(const std::string& name_or_path) {
  const std::string embedded = "sweeps/" + name_or_path + ".yaml";
  if (const auto text = embeddedFile(embedded))
    return readSweepFile(std::string(*text), "<embedded:" + embedded + ">", name_or_path, "");
  if (!fs::is_regular_file(name_or_path)) return std::nullopt;
  std::ifstream in(name_or_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  // A sweep file has `experiment:`; an experiment file never does. A file
  // that does not parse is neither: its syntax error is the message, at its
  // line (not "nothing to sweep", which is what the next check would say).
  const YAML::Node doc = pab::config::parseYamlValue(text.str(), name_or_path);
  if (!doc.IsMap() || !doc["experiment"]) return std::nullopt;
  return readSweepFile(text.str(), name_or_path, fs::path(name_or_path).stem().string(),
                       fs::path(name_or_path).parent_path().string());
}

std::vector<SweepListing> embeddedSweeps() {
  std::vector<SweepListing> out;
  for (const auto& file : embeddedFiles()) {
    const fs::path p(file.path);
    if (p.parent_path() != "sweeps" || p.extension() != ".yaml") continue;
    const std::string name = p.stem().string();
    out.push_back({name, findSweepFile(name)->description});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

}  // namespace pab::runner
