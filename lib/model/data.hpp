#pragma once
// Data: every buffer the algorithms write, sized once from a Model so that no
// algorithm allocates afterwards. One Data per thread; a Data is only valid
// for the Model it was built from.

#include <vector>

#include <Eigen/Core>

#include "model/model.hpp"

namespace pab::model {

// Inputs are Eigen::Ref<const VectorXd>: pass vectors or contiguous segments;
// an expression (q + dq) would be evaluated into a heap temporary.
// Every algorithm that takes q runs forwardKinematics(q) itself, so body and
// frame placements are always those of the last q given.
struct Data {
  explicit Data(const Model& model);

  // forwardKinematics(q): world placement of every body and frame, and each
  // joint's motion subspace in world coordinates about the world origin.
  std::vector<Placement> bodyPlacements;
  std::vector<Placement> framePlacements;
  std::vector<Vector6d> jointSubspaces;     // [0] unused (the base is 6-DOF)
  std::vector<SpatialInertia> worldInertias;  // body inertias, world frame

  // forwardKinematics(q, v): spatial velocities and the bias accelerations
  // (the acceleration with dv/dt = 0, no gravity), world frame, world origin.
  // rnea and nonlinearEffects also refresh `velocities` (not the bias terms:
  // see frameJdotV in jacobians.hpp).
  std::vector<Vector6d> velocities;
  std::vector<Vector6d> biasAccelerations;

  // crba: composite (subtree) inertias, world frame. comJacobian reuses the
  // mass and first moment only (scratch; read after crba).
  std::vector<SpatialInertia> compositeInertias;
  // rnea scratch.
  std::vector<Vector6d> accelerations;
  std::vector<Vector6d> forces;

  Eigen::MatrixXd massMatrix;      // A, nv x nv, both triangles, rotor inertia included
  Eigen::VectorXd tau;             // rnea output, nv
  Eigen::VectorXd nonlinearEffects;  // b + g, nv
  Eigen::VectorXd coriolis;        // b (Coriolis and centrifugal), nv
  Eigen::VectorXd gravity;         // g (generalised gravity force, = -J^T m g), nv

  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // m
  Eigen::Vector3d comVelocity = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d comJdotV = Eigen::Vector3d::Zero();     // m/s^2, dJcom/dt v
  Eigen::Vector3d centroidalAngularMomentum = Eigen::Vector3d::Zero();  // N m s, about the CoM
  Eigen::MatrixXd comJacobian;     // 3 x nv
};

}  // namespace pab::model
