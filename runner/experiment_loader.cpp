#include "experiment_loader.hpp"
#include "file_name.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

#include "backend.hpp"
#include "backends/lip_backend.hpp"
#include "config/did_you_mean.hpp"
#include "config/overrides.hpp"
#include "config/schema.hpp"
#include "config/yaml_writer.hpp"
#include "embedded_files.hpp"
#include "expectations.hpp"
#include "extends_key.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

// One YAML document to apply, with the name its messages carry.
struct Layer {
  std::string label;  // path as given, "<embedded:experiments/x.yaml>" or "--set k=v"
  YAML::Node node;    // the mapping without `extends`
};

struct Source {
  std::string label;
  std::string name;  // stem
  std::optional<fs::path> path;  // set for files on disk
  std::string text;
};

bool looksLikePath(const std::string& s) { return namesAFile(s) || fs::is_regular_file(s); }

std::vector<std::string> embeddedNames() {
  std::vector<std::string> names;
  for (const auto& file : embeddedFiles()) {
    const fs::path p(file.path);
    if (p.parent_path() == "experiments" && p.extension() == ".yaml")
      names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<Source> embeddedSource(const std::string& name) {
  const std::string path = "experiments/" + name + ".yaml";
  const auto text = embeddedFile(path);
  if (!text) return std::nullopt;
  return Source{"<embedded:" + path + ">", name, std::nullopt, std::string(*text)};
}

Source fileSource(const fs::path& path, const SourceLocation& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot read experiment file '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return Source{path.string(), path.stem().string(), path, text.str()};
}

[[noreturn]] void unknownExperiment(const std::string& name, const SourceLocation& where) {
  if (embeddedFile("sweeps/" + name + ".yaml"))
    throw InputError(where, "'" + name + "' is a sweep, not an experiment: run it with `pab sweep " + name + "`");
  const auto names = embeddedNames();
  std::string why = "unknown experiment '" + name + "'";
  if (auto match = config::closestMatch(name, names)) why += " (did you mean '" + *match + "'?)";
  why += "; embedded: " + config::joinNames(names) + " (or give a path to a .yaml file)";
  throw InputError(where, why);
}

// A directory given where an experiment goes (a run directory, say).
[[noreturn]] void notAnExperimentFile(const std::string& directory) {
  const fs::path inside = fs::path(directory) / "experiment.yaml";
  throw InputError({directory, 0, 0}, fs::is_regular_file(inside)
                                          ? "a directory, not an experiment file; a run directory's experiment is " +
                                                inside.string()
                                          : std::string("a directory, not an experiment file"));
}

Source findSource(const std::string& name_or_path) {
  if (looksLikePath(name_or_path)) {
    if (fs::is_directory(name_or_path)) notAnExperimentFile(name_or_path);
    if (!fs::is_regular_file(name_or_path))
      throw InputError({name_or_path, 0, 0}, "no such experiment file");
    return fileSource(name_or_path, {name_or_path, 0, 0});
  }
  if (auto source = embeddedSource(name_or_path)) return *source;
  if (fs::is_directory(name_or_path)) notAnExperimentFile(name_or_path);
  unknownExperiment(name_or_path, {"<command line>", 0, 0});
}

// A parent named by `extends` in `child`.
Source findParent(const Source& child, const std::string& parent, const SourceLocation& where) {
  if (child.path) {
    fs::path candidate = child.path->parent_path() / parent;
    if (!candidate.has_extension()) candidate += ".yaml";
    if (fs::is_regular_file(candidate)) return fileSource(candidate, where);
    if (looksLikePath(parent)) throw InputError(where, "extends: no such file '" + candidate.string() + "'");
  }
  if (auto source = embeddedSource(parent)) return *source;
  unknownExperiment(parent, where);
}

// The `extends` chain from `leaf` up, returned root first.
std::vector<Layer> layersOf(Source leaf) {
  std::vector<Layer> layers;
  std::vector<std::string> visited;
  Source current = std::move(leaf);
  while (true) {
    const std::string identity = current.path ? fs::weakly_canonical(*current.path).string() : current.label;
    const YAML::Node doc = config::parseYaml(current.text, current.label);
    std::optional<ExtendsKey> extends;
    YAML::Node rest = splitExtends(doc, current.label, "an experiment", extends);
    if (std::find(visited.begin(), visited.end(), identity) != visited.end()) {
      throw InputError({current.label, 0, 0}, "cyclic extends: " + config::joinNames(visited) + ", " + identity);
    }
    visited.push_back(identity);
    layers.push_back({current.label, rest});
    if (!extends) break;
    const Source parent = findParent(current, extends->parent, extends->where);
    const std::string parent_identity = parent.path ? fs::weakly_canonical(*parent.path).string() : parent.label;
    if (std::find(visited.begin(), visited.end(), parent_identity) != visited.end()) {
      std::string cycle;
      for (const auto& v : visited) cycle += v + " -> ";
      throw InputError(extends->where, "cyclic extends: " + cycle + parent_identity);
    }
    current = parent;
  }
  // Root first. Copy-construct rather than std::reverse: assigning one
  // yaml-cpp Node to another rebinds the shared node in place, so swapping
  // two layers would leave both holding the same document.
  return std::vector<Layer>(layers.rbegin(), layers.rend());
}

// A robot file named in an experiment file is relative to that file (as
// `extends` is); named on the command line (--set) or in an embedded
// experiment, relative to the working directory. Robot names stay names.
// Whether `key` (dotted) is one of the schema's keys or sections.
bool hasKey(const std::vector<config::SchemaRow>& rows, const std::string& key) {
  return std::any_of(rows.begin(), rows.end(), [&](const config::SchemaRow& row) {
    return row.key == key || row.key.starts_with(key + ".");
  });
}

std::string pathRelativeTo(const std::string& layer_label, const std::string& path) {
  if (fs::path(path).is_absolute()) return path;
  const bool from_file = !layer_label.starts_with("<embedded:") && !layer_label.starts_with("--set");
  if (!from_file) return path;
  return (fs::path(layer_label).parent_path() / path).lexically_normal().string();
}

std::string robotRelativeTo(const std::string& layer_label, const std::string& robot) {
  return isRobotPath(robot) ? pathRelativeTo(layer_label, robot) : robot;
}

// The terrain map (sim.terrain.file) the last layer naming it gives, found as
// a robot file is and kept absolute; empty when no layer names one.
std::string terrainFileInForce(const std::vector<Layer>& layers) {
  std::string file;
  for (const auto& layer : layers) {
    const YAML::Node root = layer.node;  // const: looking up does not insert
    if (!root.IsDefined() || !root.IsMap()) continue;
    const YAML::Node sim = root["sim"];  // an absent key is an invalid node: ask IsDefined first
    if (!sim.IsDefined() || !sim.IsMap()) continue;
    const YAML::Node terrain = sim["terrain"];
    if (!terrain.IsDefined() || !terrain.IsMap()) continue;
    const YAML::Node node = terrain["file"];
    if (node.IsDefined() && node.IsScalar() && !node.Scalar().empty())
      file = fs::absolute(pathRelativeTo(layer.label, node.Scalar())).lexically_normal().string();
  }
  return file;
}

ResolvedExperiment resolveLayers(const std::string& name, std::vector<Layer> layers,
                                 const std::vector<std::string>& overrides) {
  for (const auto& text : overrides) {
    config::Override o = config::parseOverride(text);
    layers.push_back({"--set " + o.text, o.layer});
  }

  ResolvedExperiment out;
  out.name = name;
  for (const auto& layer : layers) out.chain.push_back(layer.label);

  // The robot decides the defaults the files then override, so find it first
  // (the last layer that names it wins, as it will in the full read).
  std::string robot = out.config.robot;
  SourceLocation robot_where{"<default>", 0, 0};
  for (const auto& layer : layers) {
    const YAML::Node node = layer.node["robot"];
    if (node.IsDefined()) {
      const std::string path = "robot";
      robot = robotRelativeTo(layer.label, config::readString({layer.label, path}, node));
      robot_where = config::locate(layer.label, node);
    }
  }
  out.robot = loadRobot(robot, robot_where);
  // A robot file is kept as an absolute path, so `pab show` output (and the
  // run directory's experiment.yaml) finds it again from anywhere.
  const std::string robot_in_force = isRobotPath(robot) ? fs::absolute(robot).lexically_normal().string() : robot;
  out.config.planner = out.robot.config.planner;
  out.config.lip.step_period = out.robot.config.timing.swing;

  for (const auto& layer : layers) {
    try {
      config::readYaml(layer.node, layer.label, out.config, &out.origins);
    } catch (const InputError& e) {
      // --set takes the experiment's keys: a robot file's key says where it goes.
      const std::string prefix = "--set ";
      const std::string key = layer.label.substr(prefix.size(), layer.label.find('=') - prefix.size());
      if (!layer.label.starts_with(prefix) || hasKey(config::schemaOf(Experiment{}), key) ||
          !hasKey(config::schemaOf(RobotConfig{}), key))
        throw;
      const std::string hint = " (" + key + " is a robot-file key, `pab schema robot`: it goes in a robot file that "
                               "`extends` the robot, run with --set robot=FILE, or in `pab sweep --vary-robot`)";
      std::vector<InputError::Entry> entries = e.entries();
      entries.front().reason += hint;
      throw InputError(std::move(entries));
    }
  }
  out.config.robot = robot_in_force;
  if (const std::string terrain = terrainFileInForce(layers); !terrain.empty()) out.config.sim.terrain.file = terrain;

  const SourceLocation top{layers.empty() ? name : layers.back().label, 1, 1};
  // The experiment file (not a --set) is the natural place to report a missing key.
  SourceLocation file_top = top;
  for (auto it = layers.rbegin(); it != layers.rend(); ++it)
    if (!it->label.starts_with("--set")) {
      file_top = {it->label, 1, 1};
      break;
    }
  config::requireKeys(out.config, out.origins, file_top);

  const auto where = [&](const std::string& key) {
    auto it = out.origins.find(key);
    return it != out.origins.end() ? it->second : file_top;
  };
  if (!findBackend(out.config.backend)) {
    std::vector<std::string> names;
    for (const auto& b : backends()) names.push_back(b.name);
    std::string why = "unknown backend '" + out.config.backend + "'";
    if (auto match = config::closestMatch(out.config.backend, names)) why += " (did you mean '" + *match + "'?)";
    throw InputError(where("backend"), why + "; this pab has: " + config::joinNames(names));
  }
  planner::validate(out.config.planner, where("planner"));
  requireConsistentBounds(out.config.expect, out.origins);
  // Seed k of M is seed + k: the last one too is at most 2^63 - 1, as documented.
  constexpr auto kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  if (out.config.seeds > 1 && out.config.seed > kMaxSeed - static_cast<std::uint64_t>(out.config.seeds - 1))
    throw InputError(where("seed"), "seed = " + std::to_string(out.config.seed) + " with seeds = " +
                                        std::to_string(out.config.seeds) + " runs seeds past 2^63 - 1 (" +
                                        std::to_string(kMaxSeed) + "): seed must be at most " +
                                        std::to_string(kMaxSeed - static_cast<std::uint64_t>(out.config.seeds - 1)));
  // A name is the file's own, not inherited: a file that extends a run
  // directory's experiment.yaml is another experiment.
  if (const SourceLocation at = where("name"); at.file != file_top.file && !at.file.starts_with("--set"))
    out.config.name.clear();
  if (!out.config.name.empty()) {
    // It names the run directory, as a file's name would: one path component.
    const std::string& n = out.config.name;
    if (n.find('/') != std::string::npos || n == "." || n == "..")
      throw InputError(where("name"), "name '" + n + "' names the run directory: one path component, no '/'");
    out.name = out.config.name;
  }
  out.config.name = out.name;  // what `pab show` and the run directory's experiment.yaml record
  // What the backend needs of the experiment (and the robot as backend `sim`
  // will simulate it), before anything runs.
  if (out.config.backend == "lip") validateLipExperiment(out.config, out.origins);
  if (out.config.backend == "sim") validateSimExperiment(out.robot, out.config, out.origins);
  if (out.config.backend == "hardware") validateHardwareExperiment(out.robot, out.config, out.origins);
  return out;
}

}  // namespace

ResolvedExperiment resolveExperiment(const std::string& name_or_path,
                                     const std::vector<std::string>& overrides) {
  Source source = findSource(name_or_path);
  const std::string name = source.name;
  return resolveLayers(name, layersOf(std::move(source)), overrides);
}

ResolvedExperiment resolveExperimentText(const std::string& text, const std::string& label,
                                         const std::vector<std::string>& overrides) {
  Source source{label, fs::path(label).stem().string(), std::nullopt, text};
  return resolveLayers(source.name, layersOf(std::move(source)), overrides);
}

std::vector<ExperimentListing> embeddedExperiments() {
  std::vector<ExperimentListing> out;
  for (const auto& name : embeddedNames()) {
    const ResolvedExperiment e = resolveExperiment(name);
    out.push_back({name, e.config.description});
  }
  return out;
}

std::string showExperiment(const ResolvedExperiment& experiment) {
  std::string out = "# " + experiment.name + ", fully resolved from:";
  for (const auto& source : experiment.chain) out += "\n#   " + source;
  out += "\n# robot defaults: " + experiment.robot.source + "\n";
  return out + config::toYaml(experiment.config);
}

std::string showRobot(const ResolvedExperiment& experiment) { return showRobot(experiment.robot); }

std::string showRobot(const LoadedRobot& robot) {
  return "# robot " + robot.config.name + ", fully resolved from: " + robot.source + "\n# its URDF: " +
         robot.urdf_path + "\n# (for reading: a robot of your own `extends` it rather than copying this)\n" +
         config::toYaml(robot.config);
}

std::string experimentSchemaMarkdown() { return config::schemaMarkdown(config::schemaOf(Experiment{})); }
std::string robotSchemaMarkdown() { return config::schemaMarkdown(config::schemaOf(RobotConfig{})); }

}  // namespace pab::runner
