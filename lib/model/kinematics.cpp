#include "model/kinematics.hpp"

#include <cmath>

namespace pab::model {

namespace {

// Rotation by `angle` about the unit `axis` (Rodrigues).
Eigen::Matrix3d axisRotation(const Eigen::Vector3d& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Eigen::Matrix3d R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,
       t * x * y + s * z, t * y * y + c, t * y * z - s * x,
       t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

// Velocity of the world-origin point of a body moving with spatial velocity
// `motion`, shifted to the point x: v_x = v_O + w x x.
Eigen::Vector3d velocityAt(const Vector6d& motion, const Eigen::Vector3d& x) {
  return motion.head<3>() + motion.tail<3>().cross(x);
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q) {
  Placement& base = data.bodyPlacements[0];
  base.translation = q.head<3>();
  base.rotation = baseOrientation(q).toRotationMatrix();
  data.worldInertias[0] = model.bodies[0].inertia.transformedBy(base);

  for (int j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const Placement& parent = data.bodyPlacements[static_cast<std::size_t>(joint.parentBody)];
    Placement& body = data.bodyPlacements[static_cast<std::size_t>(joint.body)];
    const double position = q[joint.qIndex];
    const Eigen::Matrix3d jointRotation = parent.rotation * joint.placementInParent.rotation;
    const Eigen::Vector3d worldAxis = jointRotation * joint.axis;
    body.translation = parent.rotation * joint.placementInParent.translation + parent.translation;
    Vector6d& S = data.jointSubspaces[static_cast<std::size_t>(joint.body)];
    if (joint.type == JointType::Prismatic) {
      body.rotation = jointRotation;
      body.translation += worldAxis * position;
      S.head<3>() = worldAxis;
      S.tail<3>().setZero();
    } else {
      body.rotation.noalias() = jointRotation * axisRotation(joint.axis, position);
      S.head<3>() = body.translation.cross(worldAxis);
      S.tail<3>() = worldAxis;
    }
    data.worldInertias[static_cast<std::size_t>(joint.body)] =
        model.bodies[static_cast<std::size_t>(joint.body)].inertia.transformedBy(body);
  }

  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    data.framePlacements[f] =
        data.bodyPlacements[static_cast<std::size_t>(frame.body)] * frame.placementInBody;
  }
}

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  forwardKinematics(model, data, q);
  // Base: v_O = v_world + p x w (shift from the base origin to the world
  // origin); with dv/dt = 0 its spatial acceleration is [v_world x w; 0].
  const Eigen::Vector3d& p = data.bodyPlacements[0].translation;
  const Eigen::Vector3d linear = v.head<3>();
  const Eigen::Vector3d angular = v.segment<3>(3);
  data.velocities[0].head<3>() = linear + p.cross(angular);
  data.velocities[0].tail<3>() = angular;
  data.biasAccelerations[0].head<3>() = linear.cross(angular);
  data.biasAccelerations[0].tail<3>().setZero();

  for (int j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const auto b = static_cast<std::size_t>(joint.body);
    const auto parent = static_cast<std::size_t>(joint.parentBody);
    const Vector6d& S = data.jointSubspaces[b];
    const double rate = v[joint.vIndex];
    data.velocities[b] = data.velocities[parent] + S * rate;
    data.biasAccelerations[b] =
        data.biasAccelerations[parent] + crossMotion(data.velocities[b], S) * rate;
  }
}

Vector6d frameVelocity(const Model& model, const Data& data, int frame) {
  const auto f = static_cast<std::size_t>(frame);
  const Vector6d& motion = data.velocities[static_cast<std::size_t>(model.frames[f].body)];
  Vector6d out;
  out.head<3>() = velocityAt(motion, data.framePlacements[f].translation);
  out.tail<3>() = motion.tail<3>();
  return out;
}

Eigen::Vector3d pointVelocity(const Model& model, const Data& data, int frame,
                              const Eigen::Vector3d& pointInFrame) {
  const auto f = static_cast<std::size_t>(frame);
  const Vector6d& motion = data.velocities[static_cast<std::size_t>(model.frames[f].body)];
  return velocityAt(motion, data.framePlacements[f].act(pointInFrame));
}

}  // namespace pab::model
