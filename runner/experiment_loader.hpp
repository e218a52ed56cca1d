#pragma once
// Finding, layering and validating experiments.
//
// Layers, each applied by the strict reader over the previous one:
//   defaults in code -> robots/<robot>/robot.yaml (planner, timings)
//   -> the `extends` chain, root first -> the experiment file -> --set.
// A name selects an embedded experiment (experiments/<name>.yaml compiled in);
// anything that looks like a path (has a '/', ends in .yaml/.yml, or exists)
// selects a file. `extends: other` in a file looks for other.yaml beside it
// first, then for an embedded experiment.

#include <filesystem>
#include <string>
#include <vector>

#include "config/yaml_reader.hpp"
#include "experiment.hpp"
#include "robot_config.hpp"

namespace pab::runner {

struct ResolvedExperiment {
  Experiment config;
  std::string name;                // file stem or embedded name, used for run directories
  std::vector<std::string> chain;  // sources applied, root first (for messages and show)
  LoadedRobot robot;
  config::KeyOrigins origins;      // where each experiment key in force came from
};

// Loads and validates; every problem is an InputError with file:line:column.
ResolvedExperiment resolveExperiment(const std::string& name_or_path,
                                     const std::vector<std::string>& overrides = {});

// Same, from YAML text (tests, and `show` round trips). `label` names it in messages.
ResolvedExperiment resolveExperimentText(const std::string& text, const std::string& label,
                                         const std::vector<std::string>& overrides = {});

struct ExperimentListing {
  std::string name;
  std::string description;
};
// Embedded experiments, sorted by name, with their descriptions.
std::vector<ExperimentListing> embeddedExperiments();

// The fully resolved experiment as YAML: every key, with unit comments, no
// `extends`. Loading it again yields the same configuration.
std::string showExperiment(const ResolvedExperiment& experiment);

// The experiment's robot file, fully resolved (its `extends` applied): every
// key with its unit comment; the header names the file and URDF it was
// resolved from. Its `urdf` is relative to where it is written: beside the
// robot's own file as shown, beside the URDF's copy in a run directory. A
// robot of your own `extends` the robot rather than copying this.
std::string showRobot(const ResolvedExperiment& experiment);
std::string showRobot(const LoadedRobot& robot);  // an embedded robot by name, say

// The schema tables of experiments/README.md, generated from the field lists
// (`pab schema` prints them; a test keeps the README in step).
std::string experimentSchemaMarkdown();
std::string robotSchemaMarkdown();

}  // namespace pab::runner
