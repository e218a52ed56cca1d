#pragma once
// Shared helpers of the sim tests: the Mercury URDF, random states within the
// joint limits, and small URDFs written by the tests.

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "sim/simulator.hpp"

namespace pab::sim::test {

inline const std::string kMercuryUrdf = PAB_SOURCE_DIR "/robots/mercury/mercury.urdf";

// A unit quaternion (w, x, y, z) drawn uniformly, with the base at `position`.
inline Eigen::VectorXd randomConfiguration(const RobotDescription& description, const std::vector<int>& joints,
                                           std::mt19937_64& rng, const Eigen::Vector3d& position) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(7 + static_cast<int>(joints.size()));
  q.head<3>() = position;
  Eigen::Vector4d quat(normal(rng), normal(rng), normal(rng), normal(rng));
  q.segment<4>(3) = quat.normalized();
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const JointSpec& joint = description.joints[joints[k]];
    const double lo = std::max(joint.lower, -3.0), hi = std::min(joint.upper, 3.0);
    // Stay 10 % away from the stops so no limit constraint is active.
    q(7 + static_cast<int>(k)) = lo + (hi - lo) * (0.1 + 0.8 * unit(rng));
  }
  return q;
}

inline Eigen::VectorXd randomVelocity(int nv, std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(nv);
  for (int i = 0; i < nv; ++i) v(i) = scale * normal(rng);
  return v;
}

// Indices of the simulator's joints in the description, in command order.
inline std::vector<int> commandJoints(const Simulator& sim) {
  std::vector<int> out;
  for (const std::string& name : sim.jointNames()) out.push_back(sim.description().findJoint(name));
  return out;
}

// Zero gravity, direct solver, rigid constraints: the exact-dynamics setting.
inline SimParams exactParams() {
  SimParams params = idealParams();
  params.world.gravity = 0.0;
  params.world.solver = WorldParams::Solver::Direct;
  params.world.joint_erp = 0.0;
  params.world.joint_cfm = 0.0;
  return params;
}

}  // namespace pab::sim::test

namespace pab::sim::test {

// Parameters for a small test robot without LEDs: the IMU on `imu_frame`.
inline SimParams smallRobotParams(const std::string& imu_frame) {
  SimParams params = idealParams();
  params.imu.frame = imu_frame;
  params.ankles.joints.clear();
  params.foot_order.clear();
  return params;
}

// A solid box of mass m and edge lengths (x, y, z) with its collision box.
inline std::string boxUrdf(double mass, double x, double y, double z) {
  const double ixx = mass * (y * y + z * z) / 12, iyy = mass * (x * x + z * z) / 12, izz = mass * (x * x + y * y) / 12;
  const std::string size = std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z);
  return "<robot name='block'><link name='block'><inertial><mass value='" + std::to_string(mass) +
         "'/><inertia ixx='" + std::to_string(ixx) + "' iyy='" + std::to_string(iyy) + "' izz='" +
         std::to_string(izz) + "' ixy='0' ixz='0' iyz='0'/></inertial><collision><geometry><box size='" + size +
         "'/></geometry></collision></link></robot>";
}

}  // namespace pab::sim::test
