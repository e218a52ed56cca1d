#pragma once
// The robot as ODE bodies and joints (internal to lib/sim; users see Simulator).
//
// Frames: an ODE body's origin is its CoM, its axes are the body (root link)
// axes. Every conversion between the link frame and the CoM happens here:
//   p_com = p_link + R c,   v_com = v_link + w x (R c).
// Joints are built at q = 0 with the base at the world origin, because ODE
// measures hinge angles from the pose at attachment. Hinges are attached
// (child, parent) so that ODE's angle is the child's rotation relative to the
// parent about the axis, i.e. the URDF joint angle, and a positive hinge torque
// drives the child positively. Ankles are universal joints attached
// (foot, shank): axis 1 = foot roll (x, fixed in the foot), axis 2 = ankle
// pitch (y, fixed in the shank), so R_shank_foot = R_y(pitch) R_x(roll).

#include <Eigen/Geometry>
#include <ode/ode.h>
#include <vector>

#include "sim/robot_description.hpp"
#include "sim/sim_params.hpp"

namespace pab::sim {

// dInitODE2 once per process, ODE thread data per constructing thread.
void ensureOdeInitialised();

class OdeRobot {
 public:
  // `actuated` lists indices into description.joints (revolute only), in command order.
  OdeRobot(const RobotDescription& description, const WorldParams& world, std::vector<int> actuated);
  ~OdeRobot();
  OdeRobot(const OdeRobot&) = delete;
  OdeRobot& operator=(const OdeRobot&) = delete;

  int jointCount() const { return static_cast<int>(actuated_.size()); }
  int ankleCount() const { return static_cast<int>(ankles_.size()); }
  // ODE's handles, for forces and contacts: moving a body through them would
  // leave the joint and ankle angles read at the last step or setState stale.
  dWorldID world() const { return world_; }
  dBodyID body(int index) const { return bodies_[index]; }
  const RobotDescription& description() const { return description_; }

  // Places every body from the generalized state (project convention) and the
  // ankle angles [pitch, roll] and rates per ankle (zero-sized = all zero).
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& ankle_angles,
                const Eigen::VectorXd& ankle_rates);
  // The generalized state read back from the bodies and joints.
  void readState(Eigen::VectorXd& q, Eigen::VectorXd& v) const;
  void readAnkles(Eigen::VectorXd& angles, Eigen::VectorXd& rates) const;

  // ODE's hinge angle lives in (-pi, pi]; continuous joints are unwrapped
  // (updated every step: a joint turns far less than pi per step). ODE's angle
  // is read once per step and per setState (the bodies move nowhere else), not
  // on every call: it costs a quaternion product and an atan2.
  double jointAngle(int joint) const { return raw_angle_[joint] + turns_[joint]; }
  double jointRate(int joint) const { return dJointGetHingeAngleRate(hinges_[joint]); }
  double jointDamping(int joint) const { return damping_[joint]; }
  void addJointTorque(int joint, double torque) { dJointAddHingeTorque(hinges_[joint], torque); }
  // Read from ODE once per step and per setState, as the hinges' angles.
  double anklePitch(int ankle) const { return ankle_angles_[static_cast<std::size_t>(2 * ankle)]; }
  double ankleRoll(int ankle) const { return ankle_angles_[static_cast<std::size_t>(2 * ankle + 1)]; }
  double anklePitchRate(int ankle) const { return dJointGetUniversalAngle2Rate(ankles_[ankle]); }
  double ankleRollRate(int ankle) const { return dJointGetUniversalAngle1Rate(ankles_[ankle]); }
  void addAnkleTorques(int ankle, double pitch, double roll) {
    dJointAddUniversalTorques(ankles_[ankle], roll, pitch);
  }
  void setAnkleLimits(int ankle, double pitch_limit, double roll_limit);

  // World pose of a description frame, and the world velocity of its origin.
  Eigen::Isometry3d framePose(int frame) const;
  Eigen::Vector3d frameVelocity(int frame) const;
  Eigen::Vector3d bodyAngularVelocity(int body) const;
  Eigen::Vector3d centerOfMass() const;  // m, world, whole robot
  // The whole robot's CoM [m], its velocity [m/s] and the angular momentum
  // about it [N m s], world frame, from ODE's bodies (the simulated masses).
  void centroidalState(Eigen::Vector3d& com, Eigen::Vector3d& com_velocity, Eigen::Vector3d& angular_momentum) const;

  void step(double time_step);

 private:
  void unwrapAngles();
  void readAnkleAngles();
  void placeBody(int body, const Eigen::Isometry3d& link_pose, const Eigen::Vector3d& link_velocity,
                 const Eigen::Vector3d& angular_velocity);

  const RobotDescription& description_;
  WorldParams params_;
  std::vector<int> actuated_;
  std::vector<int> joint_to_actuated_;  // description joint -> command index (-1: ankle)
  std::vector<int> joint_to_ankle_;     // description joint -> ankle index (-1: hinge)
  dWorldID world_ = nullptr;
  std::vector<dBodyID> bodies_;
  std::vector<dJointID> hinges_;   // per actuated joint
  std::vector<dJointID> ankles_;   // per passive ankle
  dJointID base_weld_ = nullptr;   // WorldParams::fixed_base
  std::vector<double> damping_;    // per actuated joint, URDF <dynamics damping>
  std::vector<double> turns_;      // per actuated joint: 2 pi k added to ODE's angle
  std::vector<double> raw_angle_;  // ODE's angle after the last step or setState
  std::vector<double> ankle_angles_;  // [pitch, roll] per ankle, ODE's, as raw_angle_
  unsigned long steps_ = 0;        // seeds ODE's constraint-order shuffle (determinism)
  std::vector<Eigen::Isometry3d> pose_scratch_;
  std::vector<Eigen::Vector3d> velocity_scratch_, omega_scratch_;
};

// ODE's 3x4 row-major rotation to Eigen.
inline Eigen::Matrix3d toEigen(const dReal* r) {
  Eigen::Matrix3d out;
  out << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return out;
}

inline Eigen::Vector3d toEigenVector(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace pab::sim
