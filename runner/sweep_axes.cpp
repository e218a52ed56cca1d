#include "sweep_axes.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <regex>

#include "common/input_error.hpp"
#include "config/value_codec.hpp"
#include "config/yaml_reader.hpp"
#include "robot_config.hpp"

namespace pab::runner {

namespace {

// The values of START:STOP:COUNT, or nullopt when `list` is not of that form.
std::optional<std::vector<std::string>> rangeValues(const std::string& list, const SourceLocation& at) {
  static const std::regex range(R"(^\s*([-+.0-9eE]+)\s*:\s*([-+.0-9eE]+)\s*:\s*([0-9]+)\s*$)");
  std::smatch m;
  if (!std::regex_match(list, m, range)) return std::nullopt;
  // Each bound whole: std::stod would read "1.2.3" as 1.2 and "1e" as 1.
  const auto bound = [&](const std::string& text, const char* which) {
    double value = 0.0;
    const char* first = text.data();
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') ++first;  // from_chars takes no '+'
    const auto [end, error] = std::from_chars(first, text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
      throw InputError(at, std::string("start:stop:count: the ") + which + " '" + text +
                               "' is not a number (e.g. 0:0.06:5)");
    return value;
  };
  const double start = bound(m[1].str(), "start");
  const double stop = bound(m[2].str(), "stop");
  const long count = std::stol(m[3].str());
  if (count < 2 || count > 10000) throw InputError(at, "start:stop:count needs a count from 2 to 10000");
  std::vector<std::string> values;
  for (long i = 0; i < count; ++i) {
    const double x = i + 1 == count ? stop : start + (stop - start) * static_cast<double>(i) / static_cast<double>(count - 1);
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", x);  // 0.3, not 0.30000000000000004
    values.emplace_back(text);
  }
  return values;
}

}  // namespace

std::string yamlFlowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

bool mappingNames(const YAML::Node& value, const std::string& path) {
  if (!value.IsMap()) return false;
  const std::size_t dot = path.find('.');
  const std::string part = path.substr(0, dot);
  for (const auto& entry : value)
    if (entry.first.IsScalar() && entry.first.Scalar() == part)
      return dot == std::string::npos || mappingNames(entry.second, path.substr(dot + 1));
  return false;
}

bool keyBelow(const std::string& inner, const std::string& outer) {
  return inner.size() > outer.size() && inner.compare(0, outer.size() + 1, outer + ".") == 0;
}

std::vector<SweepAxis> parseSweepAxes(const std::string& assignment, bool robot, std::size_t group) {
  const std::string option = robot ? "--vary-robot" : "--vary";
  const SourceLocation at{option + " " + assignment, 0, 0};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(at, "expected " + option + " key.path=[v1, v2, ...] or key.path=start:stop:count");
  std::vector<SweepAxis> axes;
  const std::string keys = assignment.substr(0, eq);
  for (std::size_t start = 0;;) {
    const auto comma = keys.find(',', start);
    axes.push_back({keys.substr(start, comma - start), robot, {}, group, {}});
    if (axes.back().key.empty()) throw InputError(at, "empty key in '" + keys + "'");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const std::string list = assignment.substr(eq + 1);
  if (list.find_first_not_of(" \t") == std::string::npos)
    throw InputError(at, "no values after '" + keys + "=': give a YAML list, e.g. [0.01, 0.02], or start:stop:count");

  if (auto values = rangeValues(list, at)) {
    if (axes.size() > 1)
      throw InputError(at, "keys varied together take a list of lists, [[a1, b1], [a2, b2], ...], not start:stop:count");
    axes[0].values = std::move(*values);
    return axes;
  }
  // A value, not a document: "~" is no value, not the empty mapping a file would be.
  const YAML::Node node = config::parseYamlValue(list, at.file);
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(at, "the values must be a non-empty YAML list, e.g. [0.01, 0.02], or start:stop:count; got " +
                             (node.IsSequence()                     ? std::string("an empty list")
                              : !node.IsDefined() || node.IsNull() ? std::string("no value (empty)")
                                                                    : config::nodeKind(node)));
  for (const YAML::Node& value : node) {
    if (axes.size() == 1) {
      axes[0].values.push_back(yamlFlowText(value));
      continue;
    }
    if (!value.IsSequence() || value.size() != axes.size())
      throw InputError(at, "each value of " + std::to_string(axes.size()) + " keys varied together is a list of " +
                               std::to_string(axes.size()) + " values, one per key; got " + yamlFlowText(value));
    for (std::size_t k = 0; k < axes.size(); ++k) axes[k].values.push_back(yamlFlowText(value[k]));
  }
  return axes;
}

std::vector<std::vector<std::size_t>> sweepGrid(const std::vector<SweepAxis>& axes) {
  // One grid dimension per group (the keys of one --vary move together), in
  // the order the groups first appear.
  std::vector<std::size_t> groups, sizes;
  for (const SweepAxis& axis : axes)
    if (std::find(groups.begin(), groups.end(), axis.group) == groups.end()) {
      groups.push_back(axis.group);
      sizes.push_back(axis.values.size());
    }
  std::vector<std::vector<std::size_t>> grid{{}};
  for (const std::size_t size : sizes) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& point : grid)
      for (std::size_t v = 0; v < size; ++v) {
        next.push_back(point);
        next.back().push_back(v);
      }
    grid = std::move(next);
  }
  std::vector<std::vector<std::size_t>> points;
  for (const auto& indices : grid) {
    std::vector<std::size_t> point;
    for (const SweepAxis& axis : axes)
      point.push_back(indices[static_cast<std::size_t>(std::find(groups.begin(), groups.end(), axis.group) - groups.begin())]);
    points.push_back(std::move(point));
  }
  return points;
}

namespace {

// Dotted keys as a tree, so two keys of one section share its mapping.
struct KeyTree {
  std::map<std::string, KeyTree> children;
  std::optional<std::string> value;

  void insert(const std::string& key, const std::string& text) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
      children[key].value = text;
      return;
    }
    children[key.substr(0, dot)].insert(key.substr(dot + 1), text);
  }
  void write(std::string& out, int indent) const {
    for (const auto& [name, child] : children) {
      out += std::string(static_cast<std::size_t>(indent), ' ') + name + ":";
      if (child.value) {
        out += " " + *child.value + "\n";
      } else {
        out += "\n";
        child.write(out, indent + 2);
      }
    }
  }
};

}  // namespace

std::string robotVariantYaml(const std::string& base_robot,
                             const std::vector<std::pair<std::string, std::string>>& keys) {
  YAML::Emitter extends;
  extends << YAML::DoubleQuoted << base_robot;
  // Named for what it is, not the base robot it extends.
  std::string what = (isRobotPath(base_robot) ? robotFileName(base_robot) : base_robot) + " with";
  for (std::size_t i = 0; i < keys.size(); ++i) what += (i ? ", " : " ") + keys[i].first + "=" + keys[i].second;
  YAML::Emitter name;
  name << YAML::DoubleQuoted << what;
  std::string out = "# written by pab sweep: " + base_robot + " with the point's robot keys\nextends: " +
                    std::string(extends.c_str()) + "\nname: " + std::string(name.c_str()) + "\n";
  KeyTree tree;
  for (const auto& [key, value] : keys) tree.insert(key, value);
  tree.write(out, 0);
  return out;
}

}  // namespace pab::runner
