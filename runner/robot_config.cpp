#include "robot_config.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/did_you_mean.hpp"
#include "config/yaml_reader.hpp"
#include "embedded_files.hpp"
#include "extends_key.hpp"
#include "file_name.hpp"
#include "model/urdf_loader.hpp"
#include "model/urdf_parse.hpp"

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

// One robot file of an `extends` chain.
struct RobotFile {
  std::string source;  // "robots/<name>/robot.yaml" (embedded path) or the file's path
  std::string label;   // the file in messages
  bool on_disk = false;
  std::string text;
};

// The robot file `name_or_path` names; throws at `where` when there is none.
RobotFile findRobotFile(const std::string& name_or_path, const SourceLocation& where) {
  if (isRobotPath(name_or_path)) {
    if (auto text = readDiskFile(name_or_path)) return {name_or_path, name_or_path, true, std::move(*text)};
    // A robot's directory (robots/<name>/, as the embedded ones are laid out) means its robot.yaml.
    const fs::path in_directory = fs::path(name_or_path) / "robot.yaml";
    if (fs::is_directory(name_or_path))
      if (auto text = readDiskFile(in_directory.string()))
        return {in_directory.string(), in_directory.string(), true, std::move(*text)};
    throw InputError(where, "no such robot file '" + name_or_path + "'");
  }
  const std::string source = "robots/" + name_or_path + "/robot.yaml";
  if (const auto text = embeddedFile(source)) return {source, "<embedded:" + source + ">", false, std::string(*text)};
  const auto names = robotNames();
  throw InputError(where, "unknown robot '" + name_or_path + "'" + config::suggestionSuffix(name_or_path, names) +
                              (config::closestMatch(name_or_path, names) ? "; robots: " + config::joinNames(names) : "") +
                              " (or give a path to a robot.yaml)");
}

// The parent a robot file's `extends` names: an embedded robot, or (from a
// file on disk) a robot.yaml relative to that file.
RobotFile findParentRobot(const RobotFile& child, const ExtendsKey& extends) {
  if (!isRobotPath(extends.parent)) return findRobotFile(extends.parent, extends.where);
  if (!child.on_disk)
    throw InputError(extends.where, "an embedded robot extends an embedded robot by name, not a path");
  const fs::path path = (fs::path(child.source).parent_path() / extends.parent).lexically_normal();
  return findRobotFile(path.string(), extends.where);
}

// The `extends` chain from `leaf` up, returned root first, each document
// without its `extends` key.
std::vector<std::pair<RobotFile, YAML::Node>> robotChain(RobotFile leaf) {
  std::vector<std::pair<RobotFile, YAML::Node>> chain;
  std::vector<std::string> visited;
  RobotFile current = std::move(leaf);
  while (true) {
    std::optional<ExtendsKey> extends;
    YAML::Node rest = splitExtends(config::parseYaml(current.text, current.label), current.label, "a robot file", extends);
    visited.push_back(current.on_disk ? fs::weakly_canonical(current.source).string() : current.source);
    chain.emplace_back(current, rest);
    if (!extends) break;
    RobotFile parent = findParentRobot(current, *extends);
    const std::string identity = parent.on_disk ? fs::weakly_canonical(parent.source).string() : parent.source;
    if (std::find(visited.begin(), visited.end(), identity) != visited.end())
      throw InputError(extends->where, "cyclic extends: " + config::joinNames(visited) + ", " + identity);
    current = std::move(parent);
  }
  // Copy-construct rather than std::reverse: assigning one yaml-cpp Node to
  // another rebinds the shared node (experiment_loader.cpp says more).
  return {chain.rbegin(), chain.rend()};
}

// The URDF named by the robot file, relative to the file of the chain that
// names it (`urdf_file`): beside a robot file on disk, embedded beside an
// embedded one.
void findUrdf(LoadedRobot& robot, const RobotFile& urdf_file) {
  const SourceLocation at = robot.where("urdf");
  robot.urdf_path = (fs::path(urdf_file.source).parent_path() / robot.config.urdf).lexically_normal().string();
  if (urdf_file.on_disk) {
    robot.urdf_label = robot.urdf_path;
    auto text = readDiskFile(robot.urdf_path);
    if (!text) throw InputError(at, "URDF '" + robot.config.urdf + "' not found (looked for " + robot.urdf_path + ")");
    robot.urdf_text = std::move(*text);
    return;
  }
  robot.urdf_label = "<embedded:" + robot.urdf_path + ">";
  const auto text = embeddedFile(robot.urdf_path);
  if (!text) throw InputError(at, "URDF '" + robot.config.urdf + "' is not embedded (looked for " + robot.urdf_path + ")");
  robot.urdf_text = std::string(*text);
}

// The location of every entry of the sequence `key` ("key[i]").
void locateEntries(const YAML::Node& doc, const std::string& key, const std::string& label,
                   std::map<std::string, SourceLocation>& origins) {
  const YAML::Node list = doc[key];
  if (!list || !list.IsSequence()) return;
  std::erase_if(origins, [&](const auto& entry) { return entry.first.starts_with(key + "["); });  // a parent's list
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
  const urdf::ModelInterfaceSharedPtr urdf = model::parseUrdfStrictly(robot.urdf_text, robot.urdf_label);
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
                               std::to_string(k + 1) + lineOf(robot.where(entry("actuated_joints", k))) + ")");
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

// The controller's own frames (the floating base, the posture tasks' rows):
// links of the URDF, checked here rather than met as an unknown frame when
// the controller is built, after the run directory exists.
void checkControllerFrames(const LoadedRobot& robot, const model::Model& model) {
  const control::WalkingControllerParams& c = robot.config.controller.params;
  std::vector<std::string> links;
  for (const model::Frame& frame : model.frames) links.push_back(frame.name);
  const auto require = [&](const std::string& frame, const std::string& key) {
    if (model.findFrame(frame)) return;
    const std::string unset = robot.origins.contains(key) ? ""
                              : " (" + key + " is not set in this file: it comes from the robot it extends, or the "
                                "default; set it here)";
    throw InputError(robot.where(key), key + " names frame '" + frame + "', which is not a link of " +
                                           robot.urdf_label + config::suggestionSuffix(frame, links) + unset);
  };
  require(c.biped.base_frame, "controller.base_frame");
  for (std::size_t i = 0; i < c.kinematics.rows.size(); ++i)
    require(c.kinematics.rows[i].frame, robot.origins.contains(entry("controller.posture_tasks", i) + ".frame")
                                            ? entry("controller.posture_tasks", i) + ".frame"
                                            : "controller.posture_tasks");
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

bool isRobotPath(const std::string& name_or_path) { return namesAFile(name_or_path); }

std::string robotFileName(const std::string& path) {
  const fs::path p = fs::path(path).lexically_normal();
  if (p.filename() == "robot.yaml" && !p.parent_path().filename().empty()) return p.parent_path().filename().string();
  return p.stem().string();
}

LoadedRobot loadRobot(const std::string& name_or_path, const SourceLocation& where) {
  LoadedRobot robot;
  const auto chain = robotChain(findRobotFile(name_or_path, where));
  const RobotFile& leaf = chain.back().first;
  robot.source = leaf.source;
  robot.label = leaf.label;
  const RobotFile* urdf_file = &chain.front().first;
  config::KeyOrigins origins;
  for (const auto& [file, doc] : chain) {  // root first: each file's keys over its parent's
    config::readYaml(doc, file.label, robot.config, &origins);
    if (doc["urdf"]) urdf_file = &file;
    locateEntries(doc, "actuated_joints", file.label, origins);
    locateEntries(doc, "feet", file.label, origins);
  }
  robot.origins.insert(origins.begin(), origins.end());
  // A file that extends a robot without naming itself is not that robot: it
  // goes by its file's name (robots/<dir>/robot.yaml: <dir>), as an
  // experiment does.
  if (leaf.on_disk && chain.size() > 1 && !chain.back().second["name"].IsDefined())
    robot.config.name = robotFileName(leaf.source);
  config::requireKeys(robot.config, origins, {robot.label, 1, 1});
  planner::validate(robot.config.planner, robot.where("planner"));
  if (!leaf.on_disk && robot.config.name != name_or_path)
    throw InputError(robot.where("name"), "robot file of '" + name_or_path + "' names itself '" + robot.config.name + "'");
  checkTiming(robot);

  findUrdf(robot, *urdf_file);
  // Throws InputError at the URDF's line for XML or URDF errors.
  const model::Model model = model::buildModel(robot.urdf_text, robot.urdf_label);
  checkActuatedJoints(robot, model);
  checkFeet(robot, model);
  checkControllerFrames(robot, model);
  return robot;
}

}  // namespace pab::runner
