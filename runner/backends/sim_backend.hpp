#pragma once
// The ODE simulator (lib/sim) as a TickBackend: the robot at the control rate.
//   read():    the simulator's sensor readings as SensorData (motor encoder
//              through the transmission, joint encoder, spring deflection,
//              IMU, contact switches right/left, MoCap LEDs)
//   write():   latches the controller's JointCommand
//   advance(): the low-level servo of every joint (paper Sec. III-C: PD on the
//              motor encoder + feed-forward current, control::LowLevelController)
//              turns the command into motor currents, then one simulator step.
// Until release_time the base is held in x-y by a virtual spring-damper, a
// force the simulator applies to the base (the experimenter's hands in the
// paper's Sec. VI; facts: kp 2000 N/m, kd 300 N s/m, release at 4.5 s).
// read/write/advance allocate nothing.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "backend.hpp"
#include "backends/sim_backend_config.hpp"
#include "common/signals.hpp"
#include "control/low_level_controller.hpp"
#include "estimation/estimator.hpp"
#include "model/data.hpp"
#include "model/model.hpp"
#include "sim/simulator.hpp"

namespace pab::runner {
struct Experiment;
struct RobotConfig;
}

namespace pab::runner {

struct VirtualSpringParams {
  bool enabled = true;
  double stiffness = 2000.0;  // N/m, x and y [facts]
  double damping = 300.0;     // N s/m [facts]
  double release_time = 4.5;  // s, spring off from here on [facts]
};

// A horizontal force on the base over [start, start + duration): a push.
struct BasePush {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // N, world x-y
  double start = 0.0;     // s
  double duration = 0.0;  // s (0: none)
};

struct SimBackendParams {
  sim::SimParams sim;
  control::JointServoParams servo;  // every joint alike (Mercury's six Meka SEAs)
  std::array<std::string, 2> feet{"r_foot", "l_foot"};  // contact-switch links, right then left
  VirtualSpringParams spring;
  BasePush push;
};

// The push seed `seed` gives an experiment's sim.release_push: direction
// uniform, impulse uniform in [0, impulse], from the release for `duration`.
BasePush releasePush(double impulse, double duration, double release_time, std::uint64_t seed);

// The parameters SimStepBackend's constructor (sim_backend_run.cpp) gives the
// simulator for `robot`: the robot file's sim section, with the robot's joint
// order, its control rate as the time step, its release time and its feet.
// Used to check an experiment before it runs (validateSimExperiment).
SimBackendParams simBackendParams(const RobotConfig& robot);

// The estimators' parameters for `robot`: its estimator section, with the
// joint order, feet, IMU frame, LED pattern and order, and the ground height
// the rest of the robot file gives.
estimation::EstimatorParams estimatorParams(const RobotConfig& robot);

// The estimator an experiment's `sim.estimator` selects.
constexpr estimation::EstimatorMode estimatorMode(SimEstimator e) {
  switch (e) {
    case SimEstimator::kinematics: return estimation::EstimatorMode::Kinematics;
    case SimEstimator::mocap: return estimation::EstimatorMode::Mocap;
    case SimEstimator::oracle: return estimation::EstimatorMode::Oracle;
  }
  return estimation::EstimatorMode::Oracle;
}

class SimBackend final : public TickBackend {
 public:
  SimBackend(const std::string& urdf_path, const SimBackendParams& params);
  SimBackend(sim::RobotDescription description, const SimBackendParams& params);

  double timeStep() const override { return sim_.timeStep(); }
  void read(SensorData& sensors) override;
  void write(const JointCommand& command) override;
  void advance() override;
  const GroundTruth* groundTruth() const override { return &truth_; }

  // Puts the robot at q (project convention, joints in the simulator's order)
  // at rest, each passive ankle turned so its sole is level. `model` is the
  // controller's model of the same URDF (for the shank orientations).
  void place(const model::Model& model, const Eigen::VectorXd& q);

  // A SensorData buffer of the right sizes.
  SensorData makeSensorData() const;

  sim::Simulator& simulator() { return sim_; }
  const sim::GroundTruth& simTruth() const { return sim_truth_; }
  const Eigen::VectorXd& motorCurrent() const { return actuator_.motor_current; }
  const Eigen::Vector3d& springForce() const { return spring_force_; }
  bool baseHeld() const;
  // Column of sim::GroundTruth::foot_position / contact_force of side 0 (right) or 1 (left).
  int footColumn(int side) const { return foot_index_[static_cast<std::size_t>(side)]; }

 private:
  void refreshTruth();

  SimBackendParams params_;
  sim::Simulator sim_;
  control::LowLevelController servo_;
  sim::ActuatorCommand actuator_;
  JointCommand command_;
  sim::GroundTruth sim_truth_;
  GroundTruth truth_;
  std::array<int, 2> foot_index_{};  // simulator foot of right, left
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();  // m, spring rest position
  Eigen::Vector3d spring_force_ = Eigen::Vector3d::Zero();
};

// Backend `sim` of `pab run`: the closed loop (SimBackend + the estimator
// chosen by `sim.estimator` + control::WalkingController), one run of up to
// `steps` steps per seed, at the control rate. It is a StepBackend to the
// runner (one log row per completed step); inside, it is the tick loop
//   read(sensors); controller.update(sensors); write(command); advance().
// A seed ends at `steps` steps or a fall (controller.fall, by default the
// base below 0.6 m or tilted past 0.5 rad; control::FallDetector on ground
// truth).
class SimStepBackend final : public StepBackend {
 public:
  // The controller, estimator and simulator come from the robot file
  // (validateSimExperiment has checked it).
  explicit SimStepBackend(const Experiment& experiment);
  ~SimStepBackend() override;
  std::vector<LogColumn> columns() const override;
  std::vector<LogColumn> traceColumns() const override;  // when log.trace_every > 0
  void setTrace(LogSink* trace) override { trace_ = trace; }
  // Seeds run in control.jobs worker processes when > 1; logs and metrics
  // are the same as one process's.
  Metrics run(LogSink& log, const RunControl& control) override;

  struct SeedOutcome;  // one seed's numbers and rows (sim_seed_outcome.hpp)

 private:
  struct Setup;
  SeedOutcome runSeed(const model::Model& model, int k, const RunControl& control,
                      const std::function<void()>& step_done) const;
  void runSeedsInWorkers(const model::Model& model, int workers, const RunControl& control,
                         std::vector<SeedOutcome>& outcomes, std::vector<bool>& have, std::uint64_t& done,
                         std::uint64_t total) const;
  std::unique_ptr<Setup> setup_;
  LogSink* trace_ = nullptr;
};

}  // namespace pab::runner
