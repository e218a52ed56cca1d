#include "model/crba.hpp"

#include "model/kinematics.hpp"

namespace pab::model {

const Eigen::MatrixXd& crba(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  return crbaFromKinematics(model, data);
}

const Eigen::MatrixXd& crbaFromKinematics(const Model& model, Data& data) {
  Eigen::MatrixXd& A = data.massMatrix;
  const std::size_t bodyCount = model.bodies.size();
  for (std::size_t b = 0; b < bodyCount; ++b) data.compositeInertias[b] = data.worldInertias[b];
  const Eigen::Vector3d& basePosition = data.bodyPlacements[0].translation;

  // Children have larger indices than parents: one backward sweep builds the
  // composites and the columns. All quantities share the world frame, so
  // A(k, i) = S_k . (Ic_i S_i) needs no transform along the chain.
  for (std::size_t b = bodyCount - 1; b > 0; --b) {
    const Joint& joint = model.joints[b - 1];
    const SpatialInertia& composite = data.compositeInertias[b];
    data.compositeInertias[static_cast<std::size_t>(joint.parentBody)] += composite;
    const Vector6d F = composite * data.jointSubspaces[b];
    const int i = joint.vIndex;
    A(i, i) = data.jointSubspaces[b].dot(F) + joint.rotorInertia;
    for (int k = joint.parentBody; k > 0; k = model.bodies[static_cast<std::size_t>(k)].parent) {
      const int column = model.joints[static_cast<std::size_t>(k - 1)].vIndex;
      A(column, i) = A(i, column) = data.jointSubspaces[static_cast<std::size_t>(k)].dot(F);
    }
    // Base rows: the force and its moment about the base origin.
    A.block<3, 1>(0, i) = F.head<3>();
    A.block<3, 1>(3, i) = F.tail<3>() - basePosition.cross(F.head<3>());
    A.block<1, 6>(i, 0) = A.block<6, 1>(0, i).transpose();
  }

  // Base block: the whole tree's inertia about the base origin, world-aligned.
  const SpatialInertia total =
      data.compositeInertias[0].transformedBy(Placement{Eigen::Matrix3d::Identity(), -basePosition});
  A.block<3, 3>(0, 0) = total.mass * Eigen::Matrix3d::Identity();
  A.block<3, 3>(0, 3) = -skew(total.firstMoment);
  A.block<3, 3>(3, 0) = skew(total.firstMoment);
  A.block<3, 3>(3, 3) = 0.5 * (total.rotational + total.rotational.transpose());  // exactly symmetric
  return A;
}

}  // namespace pab::model
