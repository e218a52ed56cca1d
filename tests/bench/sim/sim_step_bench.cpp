// Cost of one Mercury simulation step (actuators + collide + world step +
// contact forces + sensors), the input to the closed loop's real-time factor
// (goal >= 30x at 1500 Hz: the whole tick within 22 us). MuJoCo's mj_step on
// the same URDF (root welded, as MuJoCo loads a URDF without a world link) is
// measured in the same binary as the reference. The same for Valkyrie and
// Atlas (28 / 27 hinges, damped ankles, joint torques: paper Sec. III-D).
//
//   sim_step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "sim/simulator.hpp"

namespace {

const std::string kUrdf = PAB_SOURCE_DIR "/robots/mercury/mercury.urdf";
const std::string kValkyrieUrdf = PAB_SOURCE_DIR "/robots/valkyrie/valkyrie.urdf";
const std::string kAtlasUrdf = PAB_SOURCE_DIR "/robots/atlas/atlas.urdf";

// Standing: base welded where the straight legs press the soles 0.2 mm into
// the ground (about 80 N per foot), so the contacts of a balancing run are
// there on every step; passive ankles and SEAs with a joint PD on the current.
void standingSetup(pab::sim::Simulator& sim) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(3) = 1.0;
  q(2) = 0.03535 + 0.4575 + 0.47 + 0.018 + 0.005 - 0.0002;
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
}

void holdJoints(const pab::sim::Simulator& sim, pab::sim::ActuatorCommand& command) {
  const auto& s = sim.sensors();
  for (int j = 0; j < sim.jointCount(); ++j) {
    const double q = s.motor_position(j) / sim.params().actuators.gear_ratio;
    const double qdot = s.motor_velocity(j) / sim.params().actuators.gear_ratio;
    command.motor_current(j) = -30.0 * q - 0.3 * qdot;  // A/rad, A s/rad
    command.joint_torque(j) = -800.0 * q - 20.0 * qdot;
  }
}

void runSteps(benchmark::State& state, pab::sim::SimParams params, bool standing) {
  params.world.fixed_base = standing;
  pab::sim::Simulator sim(kUrdf, params);
  if (standing) {
    standingSetup(sim);
  } else {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
    q(3) = 1.0, q(2) = 100.0;  // far above the ground: no contacts
    sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  }
  pab::sim::ActuatorCommand command = sim.makeCommand();
  for (int i = 0; i < 1500; ++i) {  // settle the contacts
    holdJoints(sim, command);
    sim.step(command);
  }
  for (auto _ : state) {
    holdJoints(sim, command);
    sim.step(command);
    benchmark::DoNotOptimize(sim.sensors().imu.specific_force.data());
  }
  const pab::sim::GroundTruth truth = sim.groundTruth();
  state.counters["contact_points"] = truth.contact_points;
  state.counters["normal_force_N"] = truth.contact_force.row(2).sum();
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sim.timeStep(), benchmark::Counter::kIsRate);
}

pab::sim::SimParams quick(int iterations) {
  pab::sim::SimParams params;
  params.world.solver = pab::sim::WorldParams::Solver::Quick;
  params.world.quick_iterations = iterations;
  return params;
}

// The defaults: direct solver, passive ankles, SEAs, all sensors.
void BM_MercuryStep_Standing_Direct(benchmark::State& state) { runSteps(state, pab::sim::SimParams{}, true); }
// Each sole as four corner contacts (12 LCP rows) instead of the default
// patch (6), the humanoids' choice (sim.contact.sole).
void BM_MercuryStep_Standing_Direct_Corners(benchmark::State& state) {
  pab::sim::SimParams params;
  params.contact.sole = pab::sim::ContactParams::Sole::Corners;
  runSteps(state, params, true);
}
void BM_MercuryStep_Air_Direct(benchmark::State& state) {
  pab::sim::SimParams params;
  params.world.gravity = 0.0;  // stays in the air: no contacts at all
  runSteps(state, params, false);
}
// Cost against the number of contact points (ODE keeps the first n of the box's
// 4): not a physical setting (the feet rest on fewer corners), only to show
// that the contact rows dominate the step.
void BM_MercuryStep_Standing_Direct_Points(benchmark::State& state) {
  pab::sim::SimParams params;
  params.contact.max_points_per_geom = static_cast<int>(state.range(0));
  runSteps(state, params, true);
}
void BM_MercuryStep_Standing_QuickStep(benchmark::State& state) {
  runSteps(state, quick(static_cast<int>(state.range(0))), true);
}

// A humanoid as its robot file sets it up for Sec. III-D: damped ankles (URDF
// damping only), torque-controlled joints clamped at the URDF effort, the
// controller's model (no mismatch, no extra boxes), the IMU and LEDs it has.
pab::sim::SimParams humanoidParams(const std::vector<std::string>& ankles, const std::string& imu,
                                   const std::vector<std::string>& feet) {
  pab::sim::SimParams params;
  params.ankles.mode = pab::sim::AnkleParams::Mode::Damped;
  params.ankles.joints = ankles;
  params.actuators.mode = pab::sim::ActuatorParams::Mode::JointTorque;
  params.imu.frame = imu;
  params.foot_order = feet;
  params.model_mismatch.links.clear();
  params.contact.extra_boxes.clear();
  params.contact.sole = pab::sim::ContactParams::Sole::Corners;  // as their robot files
  params.mocap.occlusions.clear();
  return params;
}

// A joint PD sized by each joint's URDF effort: full effort at 0.25 rad
// (kp = effort / 0.25 rad), kd = kp x 5 ms. Chosen so the light distal joints
// stay stable under a PD sampled at 1500 Hz (kd h / I << 1: a forearm, about
// 0.006 kg m^2 about its yaw axis, gets kd 0.5 N m s/rad) and the torso holds
// the upper body within about 0.1 rad.
struct EffortPd {
  explicit EffortPd(const pab::sim::Simulator& sim) : kp(sim.jointCount()), kd(sim.jointCount()) {
    for (int j = 0; j < sim.jointCount(); ++j) {
      const auto& joint = sim.description().joints[sim.description().findJoint(sim.jointNames()[j])];
      kp(j) = joint.effort / 0.25;  // N m/rad
      kd(j) = kp(j) * 0.005;        // N m s/rad
    }
  }
  void hold(const pab::sim::Simulator& sim, pab::sim::ActuatorCommand& command) const {
    const auto& s = sim.sensors();
    const double ratio = sim.params().actuators.gear_ratio;  // the motor encoder reads ratio x joint
    command.joint_torque = -kp.cwiseProduct(s.motor_position / ratio) - kd.cwiseProduct(s.motor_velocity / ratio);
  }
  Eigen::VectorXd kp, kd;
};

// Standing on both feet: the base welded at q = 0 where the soles press
// 0.2 mm into the ground (pelvis 1.171429 m above Valkyrie's sole box bottom,
// 0.9435 m above Atlas's: robot-models.md 2.3 / 3.3), every joint held by
// EffortPd (the damped ankles ignore theirs), 1 s settled first.
void runHumanoidSteps(benchmark::State& state, const std::string& urdf, const pab::sim::SimParams& params,
                      double pelvis_above_sole) {
  pab::sim::SimParams welded = params;
  welded.world.fixed_base = true;
  pab::sim::Simulator sim(urdf, welded);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sim.nq());
  q(3) = 1.0;
  q(2) = pelvis_above_sole - 0.0002;
  sim.setState(q, Eigen::VectorXd::Zero(sim.nv()));
  pab::sim::ActuatorCommand command = sim.makeCommand();
  const EffortPd pd(sim);
  for (int i = 0; i < 1500; ++i) {
    pd.hold(sim, command);
    sim.step(command);
  }
  for (auto _ : state) {
    pd.hold(sim, command);
    sim.step(command);
    benchmark::DoNotOptimize(sim.sensors().imu.specific_force.data());
  }
  const pab::sim::GroundTruth truth = sim.groundTruth();
  state.counters["joints"] = sim.jointCount();
  state.counters["max_joint_speed"] = truth.v.tail(sim.jointCount()).cwiseAbs().maxCoeff();  // rad/s: held still
  state.counters["contact_points"] = truth.contact_points;
  state.counters["normal_force_N"] = truth.contact_force.row(2).sum();
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sim.timeStep(), benchmark::Counter::kIsRate);
}

pab::sim::SimParams valkyrieParams() {
  return humanoidParams({"leftAnklePitch", "leftAnkleRoll", "rightAnklePitch", "rightAnkleRoll"},
                        "pelvisMiddleImu_Frame", {"rightFoot", "leftFoot"});
}
void BM_ValkyrieStep_Standing_Direct(benchmark::State& state) {
  runHumanoidSteps(state, kValkyrieUrdf, valkyrieParams(), 1.171429);
}
// The iterative solver: O(rows) per iteration instead of the direct solver's
// dense O(rows^3) (Valkyrie: 28 hinges of 5 rows, the weld, 8 contacts).
void BM_ValkyrieStep_Standing_QuickStep(benchmark::State& state) {
  pab::sim::SimParams params = valkyrieParams();
  params.world.solver = pab::sim::WorldParams::Solver::Quick;
  params.world.quick_iterations = static_cast<int>(state.range(0));
  runHumanoidSteps(state, kValkyrieUrdf, params, 1.171429);
}
void BM_AtlasStep_Standing_Direct(benchmark::State& state) {
  runHumanoidSteps(state, kAtlasUrdf,
                   humanoidParams({"l_leg_aky", "l_leg_akx", "r_leg_aky", "r_leg_akx"}, "pelvis", {"r_foot", "l_foot"}),
                   0.9435);
}

void mujocoWelded(benchmark::State& state, const std::string& urdf) {
  char error[1000] = "";
  mjModel* model = mj_loadXML(urdf.c_str(), nullptr, error, sizeof(error));
  if (!model) {
    state.SkipWithError(error);
    return;
  }
  model->opt.timestep = 1.0 / 1500.0;
  mjData* data = mj_makeData(model);
  for (int i = 0; i < model->nu; ++i) data->ctrl[i] = 0.0;
  for (int i = 0; i < model->nv; ++i) data->qfrc_applied[i] = 1.0;
  for (auto _ : state) {
    mj_step(model, data);
    benchmark::DoNotOptimize(data->qacc);
  }
  state.counters["nv"] = model->nv;
  mj_deleteData(data);
  mj_deleteModel(model);
}

void BM_MuJoCo_MercuryStep_Welded(benchmark::State& state) { mujocoWelded(state, kUrdf); }
void BM_MuJoCo_ValkyrieStep_Welded(benchmark::State& state) { mujocoWelded(state, kValkyrieUrdf); }

BENCHMARK(BM_MercuryStep_Standing_Direct);
BENCHMARK(BM_MercuryStep_Standing_Direct_Corners);
BENCHMARK(BM_MercuryStep_Air_Direct);
BENCHMARK(BM_MercuryStep_Standing_Direct_Points)->Arg(1)->Arg(2);
BENCHMARK(BM_MercuryStep_Standing_QuickStep)->Arg(20)->Arg(50);
BENCHMARK(BM_MuJoCo_MercuryStep_Welded);
BENCHMARK(BM_ValkyrieStep_Standing_Direct);
BENCHMARK(BM_ValkyrieStep_Standing_QuickStep)->Arg(20)->Arg(50);
BENCHMARK(BM_AtlasStep_Standing_Direct);
BENCHMARK(BM_MuJoCo_ValkyrieStep_Welded);

}  // namespace

BENCHMARK_MAIN();
