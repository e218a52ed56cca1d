// Experiment resolution: layering, extends, names that must exist, the
// embedded experiments, `show` round trip and the documented schema.
#include <gtest/gtest.h>

#include "config/schema.hpp"
#include "config/yaml_writer.hpp"
#include "backends/closed_loop_setup.hpp"
#include "experiment_loader.hpp"
#include "robot_config.hpp"
#include "test_files.hpp"

namespace {

using pab::InputError;
using namespace pab::runner;
using pab::test::TempDir;

template <class F>
InputError errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "none");
}

TEST(ExperimentLoader, RobotFileSuppliesDefaultsTheFileOverrides) {
  const auto e = resolveExperimentText("description: d\nplanner: {kappa: [0.2, 0.3]}\n", "x.yaml");
  EXPECT_EQ(e.config.planner.kappa.y(), 0.3);
  EXPECT_EQ(e.config.planner.height, 0.89);  // robots/mercury/robot.yaml
  EXPECT_EQ(e.config.lip.step_period, 0.33);  // robot timing.swing
  EXPECT_EQ(e.robot.config.actuated_joints,
            (std::vector<std::string>{"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"}));
}

// The two contact transitions are separate robot-file keys: the lift-off's
// (timing.transition) and the touch-down's, which the paper's phase list
// drops (timing.touchdown_transition: 0).
TEST(ExperimentLoader, TouchDownTransitionIsItsOwnKey) {
  const auto facts = resolveExperimentText("description: d\nrobot: mercury\nbackend: sim\n", "x.yaml");
  const pab::control::WalkParams& both = makeClosedLoopSetup(facts.config, true).controller.state_machine.walk;
  EXPECT_EQ(both.liftoff_transition_duration, 0.03);
  EXPECT_EQ(both.touchdown_transition_duration, 0.03);
  TempDir dir;
  dir.write("paper.yaml", "extends: mercury\nname: paper\ntiming:\n  touchdown_transition: 0\n");
  const auto paper = resolveExperimentText(
      "description: d\nrobot: " + (dir.path() / "paper.yaml").string() + "\nbackend: sim\n", "x.yaml");
  const pab::control::WalkParams& one = makeClosedLoopSetup(paper.config, true).controller.state_machine.walk;
  EXPECT_EQ(one.liftoff_transition_duration, 0.03);
  EXPECT_EQ(one.touchdown_transition_duration, 0.0);
}

TEST(ExperimentLoader, ExtendsInheritsAndOverrides) {
  TempDir dir;
  dir.write("base.yaml", "description: base\nsteps: 10\nseeds: 3\nnoise: {eta_max: 0.01}\n");
  const auto child = dir.write("child.yaml", "extends: base\nnoise: {delta_max: 0.02}\n");
  const auto e = resolveExperiment(child.string());
  EXPECT_EQ(e.config.description, "base");
  EXPECT_EQ(e.config.steps, 10);
  EXPECT_EQ(e.config.noise.eta_max, 0.01);
  EXPECT_EQ(e.config.noise.delta_max, 0.02);
  EXPECT_EQ(e.name, "child");
  // lip-case1 is lip-case2 with the two error bounds changed.
  const auto c1 = resolveExperiment("lip-case1");
  const auto c2 = resolveExperiment("lip-case2");
  EXPECT_EQ(c1.config.noise.delta_max, 0.03);
  EXPECT_EQ(c1.config.noise.eta_max, 0.045);
  EXPECT_EQ(c2.config.noise.delta_max, 0.002);
  EXPECT_EQ(c2.config.noise.eta_max, 0.015);
  EXPECT_EQ(c1.config.steps, c2.config.steps);
  EXPECT_EQ(c1.config.seeds, c2.config.seeds);
}

TEST(ExperimentLoader, UnknownExtendsIsAnErrorAtTheKey) {
  TempDir dir;
  const auto f = dir.write("a.yaml", "description: a\nextends: lip-cas2\n");
  const auto e = errorOf([&] { resolveExperiment(f.string()); });
  EXPECT_EQ(e.where().file, f.string());
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 10);
  EXPECT_NE(e.reason().find("unknown experiment 'lip-cas2' (did you mean 'lip-case2'?)"), std::string::npos) << e.reason();
}

// A second `extends` is a duplicate key at that key, not a silent replacement
// of the first.
TEST(ExperimentLoader, SecondExtendsIsADuplicateKey) {
  TempDir dir;
  const auto f = dir.write("a.yaml", "description: a\nextends: lip-case2\n  # a comment\nextends: lip-case1\n");
  const auto e = errorOf([&] { resolveExperiment(f.string()); });
  EXPECT_EQ(e.where().file, f.string());
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 1);
  EXPECT_EQ(e.reason(), "duplicate key 'extends'");
}

TEST(ExperimentLoader, CyclicExtendsIsAnError) {
  TempDir dir;
  dir.write("a.yaml", "description: a\nextends: b\n");
  dir.write("b.yaml", "extends: c\n");
  dir.write("c.yaml", "extends: a\n");
  const auto e = errorOf([&] { resolveExperiment((dir.path() / "a.yaml").string()); });
  EXPECT_EQ(e.where().file, (dir.path() / "c.yaml").string());
  EXPECT_EQ(e.where().line, 1);
  EXPECT_NE(e.reason().find("cyclic extends"), std::string::npos);
  dir.write("self.yaml", "extends: self\n");
  EXPECT_THROW(resolveExperiment((dir.path() / "self.yaml").string()), InputError);
}

TEST(ExperimentLoader, UnknownBackendListsTheKnownOnes) {
  const auto e = errorOf([] { resolveExperimentText("description: d\nbackend: lpi\n", "x.yaml"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 10);
  EXPECT_TRUE(e.reason().starts_with("unknown backend 'lpi' (did you mean 'lip'?); this pab has: lip")) << e.reason();
}

TEST(ExperimentLoader, UnknownRobotIsAnErrorAtTheKey) {
  const auto e = errorOf([] { resolveExperimentText("description: d\nrobot: mercurry\n", "x.yaml"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 8);
  EXPECT_NE(e.reason().find("unknown robot 'mercurry' (did you mean 'mercury'?)"), std::string::npos);
}

TEST(ExperimentLoader, MissingDescriptionIsRequired) {
  const auto e = errorOf([] { resolveExperimentText("steps: 3\n", "x.yaml"); });
  EXPECT_EQ(e.where().file, "x.yaml");
  EXPECT_EQ(e.reason(), "missing required key 'description'");
}

TEST(ExperimentLoader, SetOverridesAreValidatedLikeTheFile) {
  const auto e = resolveExperiment("lip-case2", {"planner.kappa=[0.1,0.1]", "noise.distribution=extreme"});
  EXPECT_EQ(e.config.planner.kappa.x(), 0.1);
  EXPECT_EQ(e.config.noise.distribution, ErrorDistribution::extreme);
  auto err = errorOf([] { resolveExperiment("lip-case2", {"planner.kappa=[0.1]"}); });
  EXPECT_EQ(err.reason(), "planner.kappa: expected a sequence of 2 numbers, got a sequence of 1");
  err = errorOf([] { resolveExperiment("lip-case2", {"noise.distribution=gauss"}); });
  EXPECT_EQ(err.reason(), "unknown value 'gauss' for noise.distribution; allowed: uniform, extreme");
  err = errorOf([] { resolveExperiment("lip-case2", {"steps=0"}); });
  EXPECT_EQ(err.reason(), "steps = 0 is out of range [1, 100000000]");
  err = errorOf([] { resolveExperiment("lip-case2", {"planer.kappa=1"}); });
  EXPECT_EQ(err.reason(), "unknown key 'planer' (did you mean 'planner'?)");
}

TEST(ExperimentLoader, UnknownEmbeddedNameSuggests) {
  const auto e = errorOf([] { resolveExperiment("lip-case3"); });
  EXPECT_NE(e.reason().find("did you mean 'lip-case"), std::string::npos) << e.reason();
}

TEST(ExperimentLoader, EveryEmbeddedExperimentLoads) {
  const auto list = embeddedExperiments();
  ASSERT_GE(list.size(), 2u);
  for (const auto& e : list) EXPECT_FALSE(e.description.empty()) << e.name;
}

// show -> load gives the identical configuration, checked field by field
// (not through the writer) after changing every section.
TEST(ExperimentLoader, ShowRoundTripsToTheIdenticalConfiguration) {
  const auto a = resolveExperiment("lip-case1", {"planner.t_prime=[0.17,0.19]", "planner.target=[0.1,-0.2]",
                                                 "planner.limits.y_max=0.41", "lip.initial_velocity=[0.3,-0.1]",
                                                 "noise.distribution=extreme", "log.seeds=3", "expect.max_step=0.35",
                                                 "seed=42", "description='with: colon \"quotes\"'"});
  const std::string shown = showExperiment(a);
  const auto b = resolveExperimentText(shown, "shown.yaml");
  const Experiment& x = a.config;
  const Experiment& y = b.config;
  EXPECT_EQ(x.description, y.description);
  EXPECT_EQ(x.robot, y.robot);
  EXPECT_EQ(x.backend, y.backend);
  EXPECT_EQ(x.seed, y.seed);
  EXPECT_EQ(x.seeds, y.seeds);
  EXPECT_EQ(x.steps, y.steps);
  EXPECT_EQ(x.planner.gravity, y.planner.gravity);
  EXPECT_EQ(x.planner.height, y.planner.height);
  EXPECT_EQ(x.planner.t_prime, y.planner.t_prime);
  EXPECT_EQ(x.planner.kappa, y.planner.kappa);
  EXPECT_EQ(x.planner.target, y.planner.target);
  EXPECT_EQ(x.planner.limits.x_min, y.planner.limits.x_min);
  EXPECT_EQ(x.planner.limits.y_max, y.planner.limits.y_max);
  EXPECT_EQ(x.planner.limits.max_com_velocity, y.planner.limits.max_com_velocity);
  EXPECT_EQ(x.lip.step_period, y.lip.step_period);
  EXPECT_EQ(x.lip.step_limit, y.lip.step_limit);
  EXPECT_EQ(x.lip.initial_position, y.lip.initial_position);
  EXPECT_EQ(x.lip.initial_velocity, y.lip.initial_velocity);
  EXPECT_EQ(x.noise.delta_max, y.noise.delta_max);
  EXPECT_EQ(x.noise.eta_max, y.noise.eta_max);
  EXPECT_EQ(x.noise.distribution, y.noise.distribution);
  EXPECT_EQ(x.log.seeds, y.log.seeds);
  EXPECT_EQ(x.expect.min_steps, y.expect.min_steps);
  EXPECT_EQ(x.expect.max_survival_rate, y.expect.max_survival_rate);
  EXPECT_EQ(x.expect.max_step, y.expect.max_step);
  EXPECT_EQ(x.expect.ball_inside_feasible, y.expect.ball_inside_feasible);
  EXPECT_EQ(x.planner.t_prime.x(), 0.17);
  EXPECT_EQ(y.seed, 42u);
  // And the text is a fixed point.
  EXPECT_EQ(pab::config::toYaml(b.config), pab::config::toYaml(a.config));
}

}  // namespace

namespace {

// experiments/README.md carries the generated schema table between markers;
// it must match the code (regenerate with `pab schema`).
TEST(ExperimentSchema, ReadmeTableMatchesTheCode) {
  const std::string readme = pab::test::readFile(PAB_SOURCE_DIR "/experiments/README.md");
  const std::string begin = "<!-- schema:experiment -->\n";
  const std::string end = "<!-- /schema:experiment -->";
  const auto b = readme.find(begin);
  const auto e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string table = readme.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(table, experimentSchemaMarkdown()) << "run `pab schema` and paste its output into experiments/README.md";
  const auto rb = readme.find("<!-- schema:robot -->\n");
  const auto re = readme.find("<!-- /schema:robot -->");
  ASSERT_NE(rb, std::string::npos);
  ASSERT_NE(re, std::string::npos);
  const std::size_t start = rb + std::string("<!-- schema:robot -->\n").size();
  EXPECT_EQ(readme.substr(start, re - start), robotSchemaMarkdown()) << "run `pab schema robot`";
}

// robots/mercury/robot.yaml writes out its whole sim section; every value is
// lib/sim's documented default (sim/sim_params.hpp, with the reasoning), so
// the file and the code cannot disagree about the simulated robot. Compared
// as printed YAML: every field, shortest round-trip numbers.
TEST(RobotFile, MercurySimSectionIsLibSimsDefaults) {
  const LoadedRobot mercury = loadRobot("mercury", pab::SourceLocation{});
  EXPECT_EQ(pab::config::toYaml(mercury.config.sim, false), pab::config::toYaml(RobotSim{}, false));
  EXPECT_TRUE(mercury.origins.contains("sim.mocap.occlusions[5]"));  // written out, not defaulted
  EXPECT_TRUE(mercury.origins.contains("sim.base_spring.damping"));
}

// The same for the controller section: the file and
// control::mercuryWalkingControllerParams() agree on every value.
TEST(RobotFile, MercuryControllerSectionIsTheCodesMercury) {
  const LoadedRobot mercury = loadRobot("mercury", pab::SourceLocation{});
  EXPECT_EQ(pab::config::toYaml(mercury.config.controller, false), pab::config::toYaml(RobotController{}, false));
  EXPECT_TRUE(mercury.origins.contains("controller.posture_tasks[2]"));
  EXPECT_TRUE(mercury.origins.contains("controller.safety.max_consecutive_qp_failures"));
}

TEST(RobotFile, MercuryEstimatorSectionIsLibEstimationsDefaults) {
  const LoadedRobot mercury = loadRobot("mercury", pab::SourceLocation{});
  EXPECT_EQ(pab::config::toYaml(mercury.config.estimator, false), pab::config::toYaml(RobotEstimator{}, false));
  EXPECT_TRUE(mercury.origins.contains("estimator.mocap.history_ticks"));
}

}  // namespace
