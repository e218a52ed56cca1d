#pragma once
// MuJoCo as an independent reference for PAB's dynamics (and the simulator's
// tests). The MJCF is written here straight from urdfdom's parse of the URDF,
// not from pab::model::Model, so the two sides share only the URDF.
//
// The one place where PAB's velocity convention meets MuJoCo's:
//   PAB     v    = [v_world, omega_world, joints (PAB order)]
//   MuJoCo  qvel = [v_world, omega_body,  joints (MJCF order)]
// qvel = T(q) v with T = diag(I, R^T, P); generalised forces map with T^T
// (tau_pab = T^T tau_mj), mass matrices as T^T M T, Jacobians as J T.
// Both use qpos/q = [p, quat wxyz, joints].
//
// Build: add ${PROJECT_SOURCE_DIR}/tests/support/mujoco_reference.cpp to the
// test's SOURCES and link pab::model mujoco::mujoco.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/model.hpp"

namespace pab::test {

// MJCF for the URDF text: a <freejoint/> on the root link, one body per link
// (fixed joints become bodies without joints), a site named after each link
// at its origin, full inertia tensors, `armature` (kg m^2 per joint name) as
// MuJoCo's rotor inertia.
std::string mjcfFromUrdf(const std::string& urdfXml, const std::map<std::string, double>& armature,
                         const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

std::string readFile(const std::string& path);

class MujocoReference {
 public:
  // `model` gives the PAB joint order and rotor inertias; `urdfXml` is the
  // URDF it was built from.
  MujocoReference(const pab::model::Model& model, const std::string& urdfXml);
  ~MujocoReference();
  MujocoReference(const MujocoReference&) = delete;
  MujocoReference& operator=(const MujocoReference&) = delete;

  const mjModel* mujocoModel() const { return m_; }
  mjData* mujocoData() { return d_; }

  // Conventions (see top of file).
  void toMujoco(const Eigen::VectorXd& q, const Eigen::VectorXd& v, mjtNum* qpos, mjtNum* qvel) const;
  void fromMujoco(const mjtNum* qpos, const mjtNum* qvel, Eigen::VectorXd& q, Eigen::VectorXd& v) const;
  // T(q): qvel = T v.
  Eigen::MatrixXd velocityMap(const Eigen::VectorXd& q) const;
  int mujocoDof(int pabVelocityIndex) const { return dofOfV_[static_cast<std::size_t>(pabVelocityIndex)]; }

  // Sets qpos/qvel and runs mj_kinematics, mj_comPos, mj_comVel.
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  // All in PAB's convention, at the last setState.
  Eigen::MatrixXd massMatrix();                  // mj_crb (armature included)
  Eigen::VectorXd biasForces();                  // b + g: mj_rne, qacc = 0
  Eigen::VectorXd gravityForces();               // g: mj_rne at qvel = 0
  Eigen::MatrixXd frameJacobian(const std::string& link);  // 6 x nv [linear; angular]
  Eigen::MatrixXd pointJacobian(const std::string& link, const Eigen::Vector3d& pointInLink);  // 3 x nv
  Eigen::Matrix<double, 6, 1> frameJdotV(const std::string& link);  // [linear; angular], no gravity
  Eigen::Vector3d framePosition(const std::string& link) const;
  Eigen::Vector3d com() const;
  Eigen::MatrixXd comJacobian();                 // 3 x nv
  Eigen::Vector3d centroidalAngularMomentum();   // mj_subtreeVel: about the CoM, world frame

 private:
  int site(const std::string& link) const;

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int nv_ = 0;
  Eigen::VectorXd q_, v_;
  std::vector<int> dofOfV_;    // PAB v index -> MuJoCo dof
  std::vector<int> qposOfQ_;   // PAB q index -> MuJoCo qpos
};

}  // namespace pab::test
