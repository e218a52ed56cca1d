#include "robot_config.hpp"

#include <algorithm>
#include <filesystem>

#include "config/did_you_mean.hpp"
#include "config/yaml_reader.hpp"
#include "embedded_files.hpp"

namespace pab::runner {

std::vector<std::string> robotNames() {
  std::vector<std::string> names;
  for (const auto& file : embeddedFiles()) {
    const std::filesystem::path p(file.path);
    if (p.filename() == "robot.yaml" && p.parent_path().parent_path() == "robots")
      names.push_back(p.parent_path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

LoadedRobot loadRobot(const std::string& name, const SourceLocation& where) {
  LoadedRobot robot;
  robot.source = "robots/" + name + "/robot.yaml";
  const auto text = embeddedFile(robot.source);
  if (!text) {
    const auto names = robotNames();
    throw InputError(where, "unknown robot '" + name + "'" + config::suggestionSuffix(name, names) +
                                (config::closestMatch(name, names) ? "; robots: " + config::joinNames(names) : ""));
  }
  const std::string label = "<embedded:" + robot.source + ">";
  config::KeyOrigins origins;
  config::readYaml(config::parseYaml(std::string(*text), label), label, robot.config, &origins);
  config::requireKeys(robot.config, origins, {label, 1, 1});
  planner::validate(robot.config.planner, origins.contains("planner") ? origins["planner"] : SourceLocation{label, 1, 1});
  if (robot.config.name != name)
    throw InputError(origins["name"], "robot file of '" + name + "' names itself '" + robot.config.name + "'");

  robot.urdf_path = (std::filesystem::path("robots") / name / robot.config.urdf).lexically_normal().string();
  const auto urdf = embeddedFile(robot.urdf_path);
  if (!urdf) throw InputError(origins["urdf"], "URDF '" + robot.config.urdf + "' is not embedded (looked for " + robot.urdf_path + ")");
  robot.urdf_text = std::string(*urdf);
  // Every named joint and foot frame must exist in the URDF: a cheap textual
  // check here (name attribute of a joint / link); the model loader checks
  // the rest when it builds the tree.
  for (const auto& joint : robot.config.actuated_joints)
    if (robot.urdf_text.find("<joint name=\"" + joint + "\"") == std::string::npos)
      throw InputError(origins["actuated_joints"], "joint '" + joint + "' is not in " + robot.urdf_path);
  for (const auto& foot : robot.config.feet)
    if (robot.urdf_text.find("<link name=\"" + foot + "\"") == std::string::npos)
      throw InputError(origins["feet"], "foot frame '" + foot + "' is not a link of " + robot.urdf_path);
  return robot;
}

}  // namespace pab::runner
