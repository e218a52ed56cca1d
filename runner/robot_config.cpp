#include "robot_config.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/did_you_mean.hpp"
#include "config/yaml_reader.hpp"
#include "embedded_files.hpp"
#include "model/urdf_loader.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> readDiskFile(const fs::path& path) {
  if (!fs::is_regular_file(path)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The robot file's text and its names; throws at `where` when there is none.
std::string findRobotFile(const std::string& name_or_path, const SourceLocation& where, LoadedRobot& robot) {
  if (isRobotPath(name_or_path)) {
    robot.source = robot.label = name_or_path;
    if (auto text = readDiskFile(name_or_path)) return *text;
    throw InputError(where, "no such robot file '" + name_or_path + "'");
  }
  robot.source = "robots/" + name_or_path + "/robot.yaml";
  robot.label = "<embedded:" + robot.source + ">";
  if (const auto text = embeddedFile(robot.source)) return std::string(*text);
  const auto names = robotNames();
  throw InputError(where, "unknown robot '" + name_or_path + "'" + config::suggestionSuffix(name_or_path, names) +
                              (config::closestMatch(name_or_path, names) ? "; robots: " + config::joinNames(names) : "") +
                              " (or give a path to a robot.yaml)");
}

// The URDF named by the robot file: beside a robot file on disk, embedded
// beside an embedded one.
void findUrdf(LoadedRobot& robot, bool on_disk) {
  const SourceLocation at = robot.where("urdf");
  if (on_disk) {
    robot.urdf_path = (fs::path(robot.source).parent_path() / robot.config.urdf).lexically_normal().string();
    robot.urdf_label = robot.urdf_path;
    auto text = readDiskFile(robot.urdf_path);
    if (!text) throw InputError(at, "URDF '" + robot.config.urdf + "' not found (looked for " + robot.urdf_path + ")");
    robot.urdf_text = std::move(*text);
    return;
  }
  robot.urdf_path = (fs::path(robot.source).parent_path() / robot.config.urdf).lexically_normal().string();
  robot.urdf_label = "<embedded:" + robot.urdf_path + ">";
  const auto text = embeddedFile(robot.urdf_path);
  if (!text) throw InputError(at, "URDF '" + robot.config.urdf + "' is not embedded (looked for " + robot.urdf_path + ")");
  robot.urdf_text = std::string(*text);
}

// The location of every entry of the sequence `key` ("key[i]").
void locateEntries(const YAML::Node& doc, const std::string& key, const std::string& label,
                   std::map<std::string, SourceLocation>& origins) {
  const YAML::Node list = doc[key];
  if (!list.IsSequence()) return;
  for (std::size_t i = 0; i < list.size(); ++i)
    origins[key + "[" + std::to_string(i) + "]"] = config::locate(label, list[i]);
}

std::string entry(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

// The first index before `i` that holds the same name, or npos.
std::size_t earlierDuplicate(const std::vector<std::string>& names, std::size_t i) {
  for (std::size_t k = 0; k < i; ++k)
    if (names[k] == names[i]) return k;
  return std::string::npos;
}

std::string lineOf(const SourceLocation& at) {
  return at.line > 0 ? " at line " + std::to_string(at.line) + ", column " + std::to_string(at.column) : "";
}

// actuated_joints: each a movable joint of the URDF, once; every movable joint
// listed; parents before children (the model's joint order needs it).
void checkActuatedJoints(const LoadedRobot& robot, const model::Model& model) {
  const std::vector<std::string>& listed = robot.config.actuated_joints;
  std::vector<std::string> movable;
  for (const model::Joint& joint : model.joints) movable.push_back(joint.name);
  // urdfdom parses here only after the model loader accepted the same text.
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(robot.urdf_text);
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const std::string& name = listed[i];
    const SourceLocation at = robot.where(entry("actuated_joints", i));
    if (std::find(movable.begin(), movable.end(), name) == movable.end()) {
      const urdf::JointConstSharedPtr joint = urdf ? urdf->getJoint(name) : nullptr;
      if (joint)
        throw InputError(at, "joint '" + name + "' of " + robot.urdf_label +
                                 " is fixed; actuated_joints lists the movable joints: " + config::joinNames(movable));
      throw InputError(at, "joint '" + name + "' is not a movable joint of " + robot.urdf_label +
                               config::suggestionSuffix(name, movable));
    }
    if (const std::size_t k = earlierDuplicate(listed, i); k != std::string::npos)
      throw InputError(at, "joint '" + name + "' is listed twice in actuated_joints (first as entry " +
                               std::to_string(k) + lineOf(robot.where(entry("actuated_joints", k))) + ")");
  }
  for (const std::string& name : movable)
    if (std::find(listed.begin(), listed.end(), name) == listed.end())
      throw InputError(robot.where("actuated_joints"),
                       "actuated_joints lacks joint '" + name + "', a movable joint of " + robot.urdf_label +
                           " (every movable joint is listed once)");
  model::ModelOptions options;
  options.jointOrder = listed;
  try {
    (void)model::buildModel(robot.urdf_text, robot.urdf_label, options);
  } catch (const InputError& e) {
    throw InputError(robot.where("actuated_joints"), "actuated_joints: " + e.reason());
  }
}

// feet: exactly two distinct links of the URDF, right then left.
void checkFeet(const LoadedRobot& robot, const model::Model& model) {
  const std::vector<std::string>& feet = robot.config.feet;
  if (feet.size() != 2)
    throw InputError(robot.where("feet"), "feet must name exactly two foot frames (right, left), got " +
                                              std::to_string(feet.size()));
  std::vector<std::string> links;
  for (const model::Frame& frame : model.frames) links.push_back(frame.name);
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const SourceLocation at = robot.where(entry("feet", i));
    if (!model.findFrame(feet[i]))
      throw InputError(at, "foot frame '" + feet[i] + "' is not a link of " + robot.urdf_label +
                               config::suggestionSuffix(feet[i], links));
    if (earlierDuplicate(feet, i) != std::string::npos)
      throw InputError(at, "feet names '" + feet[i] + "' twice: the right and the left foot are different links");
  }
}

// The walking state machine initialises the joints, lifts the body, then holds
// it until the release (control::WalkingStateMachine refuses otherwise).
void checkTiming(const LoadedRobot& robot) {
  const RobotTiming& t = robot.config.timing;
  if (t.release_time < t.init_duration + t.lift_duration) {
    std::ostringstream why;
    why << "timing.release_time = " << t.release_time << " s comes before the end of the lift-up: it must be >= "
        << "timing.init_duration + timing.lift_duration = " << t.init_duration + t.lift_duration << " s";
    throw InputError(robot.where("timing.release_time"), why.str());
  }
}

}  // namespace

SourceLocation LoadedRobot::where(const std::string& key) const {
  const auto it = origins.find(key);
  return it != origins.end() ? it->second : SourceLocation{label, 1, 1};
}

std::vector<std::string> robotNames() {
  std::vector<std::string> names;
  for (const auto& file : embeddedFiles()) {
    const fs::path p(file.path);
    if (p.filename() == "robot.yaml" && p.parent_path().parent_path() == "robots")
      names.push_back(p.parent_path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool isRobotPath(const std::string& name_or_path) {
  return name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml") ||
         name_or_path.ends_with(".yml");
}

LoadedRobot loadRobot(const std::string& name_or_path, const SourceLocation& where) {
  LoadedRobot robot;
  const bool on_disk = isRobotPath(name_or_path);
  const std::string text = findRobotFile(name_or_path, where, robot);
  const YAML::Node doc = config::parseYaml(text, robot.label);
  config::KeyOrigins origins;
  config::readYaml(doc, robot.label, robot.config, &origins);
  robot.origins.insert(origins.begin(), origins.end());
  locateEntries(doc, "actuated_joints", robot.label, robot.origins);
  locateEntries(doc, "feet", robot.label, robot.origins);
  config::requireKeys(robot.config, origins, {robot.label, 1, 1});
  planner::validate(robot.config.planner, robot.where("planner"));
  if (!on_disk && robot.config.name != name_or_path)
    throw InputError(robot.where("name"), "robot file of '" + name_or_path + "' names itself '" + robot.config.name + "'");
  checkTiming(robot);

  findUrdf(robot, on_disk);
  // Throws InputError at the URDF's line for XML or URDF errors.
  const model::Model model = model::buildModel(robot.urdf_text, robot.urdf_label);
  checkActuatedJoints(robot, model);
  checkFeet(robot, model);
  return robot;
}

}  // namespace pab::runner
