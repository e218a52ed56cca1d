#pragma once
// RobotState: what the planner and the controller see each tick, whichever
// estimator produced it (estimator.hpp). Sized once by resize(); update()
// only writes into it.

#include <Eigen/Core>

#include <cstdint>

namespace pab::estimation {

// The foot the kinematics hangs the base from. Same numbering as the contact
// switches in SensorData::foot_contact and control::Side (right 0, left 1).
enum class StanceSide : std::uint8_t { Right = 0, Left = 1 };
constexpr int index(StanceSide side) { return static_cast<int>(side); }
constexpr StanceSide opposite(StanceSide side) {
  return side == StanceSide::Right ? StanceSide::Left : StanceSide::Right;
}

struct RobotState {
  double time = 0.0;  // [s] SensorData::time of the tick this estimate is for
  // Project convention (model/model.hpp): q = [p, quat w x y z, joints] (nq),
  // v = [world linear velocity of the base origin, world angular, joints] (nv).
  Eigen::VectorXd q;
  Eigen::VectorXd v;
  StanceSide stance = StanceSide::Right;

  // The planner's "CoM state". The paper uses the base position as the CoM
  // (Sec. V-A: the difference is negligible, Fig. 6(a), and it decouples the
  // state from the swing-leg motion), so these are copies of q.head<3>() and
  // v.head<3>(), kept as named fields so the planner never reads the model CoM
  // by mistake.
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();  // [m] world
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  // [m/s] world

  // Diagnostics for logging (paper Fig. 6 and 7(c)); nothing downstream may
  // control on them.
  Eigen::Vector3d model_com = Eigen::Vector3d::Zero();                // [m] full-model CoM at the estimated q
  Eigen::Vector3d kinematic_base_position = Eigen::Vector3d::Zero();  // [m] kinematics-only base
  Eigen::Vector3d kinematic_base_velocity = Eigen::Vector3d::Zero();  // [m/s]
  double mocap_capture_time = -1.0;  // [s] capture stamp of the last fused packet, < 0 if none
  int mocap_leds_fused = 0;          // body LEDs used from that packet

  void resize(Eigen::Index nq, Eigen::Index nv) {
    q.setZero(nq);
    q[3] = 1.0;  // identity quaternion
    v.setZero(nv);
  }
  Eigen::Vector3d basePosition() const { return q.head<3>(); }
  Eigen::Vector3d baseVelocity() const { return v.head<3>(); }
};

}  // namespace pab::estimation
