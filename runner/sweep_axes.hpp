#pragma once
// The axes of `pab sweep`: what --vary and --vary-robot name, the grid they
// span, and the robot file of a point that sets robot keys.

#include <string>
#include <utility>
#include <vector>

#include "common/input_error.hpp"

namespace YAML {
class Node;
}

namespace pab::runner {

// One swept key and its values, each as YAML flow text ("0.01", "[0.1, 0.1]").
struct SweepAxis {
  std::string key;   // dotted path
  bool robot = false;  // a key of the robot file rather than of the experiment
  std::vector<std::string> values;
  std::size_t group = 0;  // keys of one group (one --vary) take their values together
  SourceLocation origin;  // where a sweep file names it; empty file: the command line
  std::string label() const { return robot ? "robot:" + key : key; }
};

// One --vary (robot: --vary-robot): "KEY=[v1, v2, ...]" (a YAML sequence),
// "KEY=START:STOP:COUNT" (COUNT >= 2 evenly spaced numbers, both ends
// included), or "KEY1,KEY2=[[a1, b1], [a2, b2], ...]" for keys that move
// together (one axis each, all in `group`). Throws InputError (at
// "--vary ..." or "--vary-robot ...") for anything else.
std::vector<SweepAxis> parseSweepAxes(const std::string& assignment, bool robot, std::size_t group);

// Every combination of the groups' values, the last group varying fastest;
// each point holds one value index per axis (the same for axes of a group).
std::vector<std::vector<std::size_t>> sweepGrid(const std::vector<SweepAxis>& axes);

// A YAML value as one line of flow text ("0.01", "[0.1, 0.1]"), as the axes
// keep their values.
std::string yamlFlowText(const YAML::Node& node);

// Whether `value` is a mapping that names dotted `path` inside it
// (`noise: {eta_max: 0.05}` names eta_max).
bool mappingNames(const YAML::Node& value, const std::string& path);

// Whether dotted key `inner` lies below `outer` (noise.eta_max below noise).
bool keyBelow(const std::string& inner, const std::string& outer);

// A robot file that `extends: base_robot` (a robot name or a robot.yaml path)
// and sets `keys` (dotted path, YAML flow value), nested as YAML.
std::string robotVariantYaml(const std::string& base_robot,
                             const std::vector<std::pair<std::string, std::string>>& keys);

}  // namespace pab::runner
