#include "sweep_axes.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <map>
#include <optional>
#include <regex>

#include "common/input_error.hpp"
#include "config/value_codec.hpp"
#include "config/yaml_reader.hpp"

namespace pab::runner {

SweepAxis parseSweepAxis(const std::string& assignment, bool robot) {
  const std::string option = robot ? "--vary-robot" : "--vary";
  const SourceLocation at{option + " " + assignment, 0, 0};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(at, "expected " + option + " key.path=[v1, v2, ...] or key.path=start:stop:count");
  SweepAxis axis;
  axis.key = assignment.substr(0, eq);
  axis.robot = robot;
  const std::string list = assignment.substr(eq + 1);

  static const std::regex range(R"(^\s*([-+.0-9eE]+)\s*:\s*([-+.0-9eE]+)\s*:\s*([0-9]+)\s*$)");
  if (std::smatch m; std::regex_match(list, m, range)) {
    double start = 0.0, stop = 0.0;
    try {
      start = std::stod(m[1].str());
      stop = std::stod(m[2].str());
    } catch (const std::exception&) {
      throw InputError(at, "start:stop:count needs two numbers, got '" + m[1].str() + "' and '" + m[2].str() + "'");
    }
    const long count = std::stol(m[3].str());
    if (count < 2 || count > 10000) throw InputError(at, "start:stop:count needs a count from 2 to 10000");
    for (long i = 0; i < count; ++i) {
      const double x = i + 1 == count ? stop : start + (stop - start) * static_cast<double>(i) / static_cast<double>(count - 1);
      char text[32];
      std::snprintf(text, sizeof text, "%.12g", x);  // 0.3, not 0.30000000000000004
      axis.values.emplace_back(text);
    }
    return axis;
  }
  const YAML::Node node = config::parseYaml(list, at.file);
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(at, "the values must be a non-empty YAML list, e.g. [0.01, 0.02], or start:stop:count; got " +
                             (node.IsSequence() ? std::string("an empty list") : config::nodeKind(node)));
  for (const YAML::Node& value : node) {
    YAML::Emitter out;
    out << YAML::Flow << value;
    axis.values.emplace_back(out.c_str());
  }
  return axis;
}

std::vector<std::vector<std::size_t>> sweepGrid(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<std::size_t>> grid{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& point : grid)
      for (std::size_t v = 0; v < axis.values.size(); ++v) {
        next.push_back(point);
        next.back().push_back(v);
      }
    grid = std::move(next);
  }
  return grid;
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
  std::string out = "# written by pab sweep: " + base_robot + " with the point's robot keys\nextends: " +
                    std::string(extends.c_str()) + "\n";
  KeyTree tree;
  for (const auto& [key, value] : keys) tree.insert(key, value);
  tree.write(out, 0);
  return out;
}

}  // namespace pab::runner
