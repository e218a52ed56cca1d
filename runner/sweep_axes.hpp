#pragma once
// The axes of `pab sweep`: what --vary and --vary-robot name, the grid they
// span, and the robot file of a point that sets robot keys.

#include <string>
#include <utility>
#include <vector>

namespace pab::runner {

// One swept key and its values, each as YAML flow text ("0.01", "[0.1, 0.1]").
struct SweepAxis {
  std::string key;   // dotted path
  bool robot = false;  // a key of the robot file rather than of the experiment
  std::vector<std::string> values;
  std::string label() const { return robot ? "robot:" + key : key; }
};

// "KEY=[v1, v2, ...]" (a YAML sequence) or "KEY=START:STOP:COUNT" (COUNT >= 2
// evenly spaced numbers, both ends included). Throws InputError (at
// "--vary KEY=..." or "--vary-robot KEY=...") for anything else.
SweepAxis parseSweepAxis(const std::string& assignment, bool robot);

// Every combination of the axes' values, the last axis varying fastest; each
// point holds one value index per axis.
std::vector<std::vector<std::size_t>> sweepGrid(const std::vector<SweepAxis>& axes);

// A robot file that `extends: base_robot` (a robot name or a robot.yaml path)
// and sets `keys` (dotted path, YAML flow value), nested as YAML.
std::string robotVariantYaml(const std::string& base_robot,
                             const std::vector<std::pair<std::string, std::string>>& keys);

}  // namespace pab::runner
