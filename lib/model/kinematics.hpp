#pragma once
// Forward kinematics: placements (and velocities) of every body and frame.

#include "model/configuration.hpp"
#include "model/data.hpp"

namespace pab::model {

// Fills data.bodyPlacements, framePlacements, jointSubspaces, worldInertias.
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q);
// Also data.velocities and data.biasAccelerations (needed by the JdotV helpers).
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

// After forwardKinematics: world position and rotation of a frame.
inline const Eigen::Vector3d& framePosition(const Data& data, int frame) {
  return data.framePlacements[static_cast<std::size_t>(frame)].translation;
}
inline const Eigen::Matrix3d& frameRotation(const Data& data, int frame) {
  return data.framePlacements[static_cast<std::size_t>(frame)].rotation;
}
// World position of a point given in a frame's coordinates.
inline Eigen::Vector3d pointPosition(const Data& data, int frame, const Eigen::Vector3d& pointInFrame) {
  return data.framePlacements[static_cast<std::size_t>(frame)].act(pointInFrame);
}

// After forwardKinematics(q, v): world-aligned [linear; angular] velocity of a
// frame (linear = velocity of the frame origin), and of a point on it.
Vector6d frameVelocity(const Model& model, const Data& data, int frame);
Eigen::Vector3d pointVelocity(const Model& model, const Data& data, int frame,
                              const Eigen::Vector3d& pointInFrame);

}  // namespace pab::model
