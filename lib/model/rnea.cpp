#include "model/rnea.hpp"

#include "model/kinematics.hpp"

namespace pab::model {

namespace {

// One recursion for all variants; the flags drop the terms that are zero so
// gravityForces and coriolisCentrifugal cost no more than they need. Reads
// the placements, subspaces and world inertias of the last forwardKinematics.
template <bool WithVelocity, bool WithAcceleration, bool WithGravity>
void inverseDynamics(const Model& model, Data& data, const double* v, const double* a, Eigen::VectorXd& tau) {
  const Eigen::Vector3d& p = data.bodyPlacements[0].translation;

  // Base motion, world origin: v_O = v_world + p x w; a_O = dv_world/dt +
  // p x dw/dt + v_world x w, minus gravity (the world accelerates upwards).
  Vector6d& a0 = data.accelerations[0];
  a0.setZero();
  if constexpr (WithVelocity) {
    const Eigen::Vector3d linear(v[0], v[1], v[2]), angular(v[3], v[4], v[5]);
    Vector6d& v0 = data.velocities[0];
    v0.head<3>() = linear + p.cross(angular);
    v0.tail<3>() = angular;
    a0.head<3>() = linear.cross(angular);
  }
  if constexpr (WithAcceleration) {
    const Eigen::Vector3d linear(a[0], a[1], a[2]), angular(a[3], a[4], a[5]);
    a0.head<3>() += linear + p.cross(angular);
    a0.tail<3>() = angular;
  }
  if constexpr (WithGravity) a0.head<3>() -= model.gravity;

  const std::size_t bodyCount = model.bodies.size();
  auto bodyForce = [&](std::size_t b) {
    const SpatialInertia& Y = data.worldInertias[b];
    data.forces[b] = Y * data.accelerations[b];
    if constexpr (WithVelocity) data.forces[b] += crossForce(data.velocities[b], Y * data.velocities[b]);
  };
  bodyForce(0);
  for (std::size_t b = 1; b < bodyCount; ++b) {
    const Joint& joint = model.joints[b - 1];
    const auto parent = static_cast<std::size_t>(joint.parentBody);
    const Vector6d& S = data.jointSubspaces[b];
    data.accelerations[b] = data.accelerations[parent];
    if constexpr (WithVelocity) {
      const double rate = v[joint.vIndex];
      data.velocities[b] = data.velocities[parent] + S * rate;
      data.accelerations[b] += crossMotion(data.velocities[b], S) * rate;
    }
    if constexpr (WithAcceleration) data.accelerations[b] += S * a[joint.vIndex];
    bodyForce(b);
  }

  for (std::size_t b = bodyCount - 1; b > 0; --b) {
    const Joint& joint = model.joints[b - 1];
    double t = data.jointSubspaces[b].dot(data.forces[b]);
    if constexpr (WithAcceleration) t += joint.rotorInertia * a[joint.vIndex];
    tau[joint.vIndex] = t;
    data.forces[static_cast<std::size_t>(joint.parentBody)] += data.forces[b];
  }
  const Vector6d& f0 = data.forces[0];
  tau.head<3>() = f0.head<3>();
  tau.segment<3>(3) = f0.tail<3>() - p.cross(f0.head<3>());
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                            ConstVectorRef a) {
  forwardKinematics(model, data, q);
  inverseDynamics<true, true, true>(model, data, v.data(), a.data(), data.tau);
  return data.tau;
}

const Eigen::VectorXd& nonlinearEffects(const Model& model, Data& data, ConstVectorRef q,
                                        ConstVectorRef v) {
  forwardKinematics(model, data, q);
  return nonlinearEffectsFromKinematics(model, data, v);
}

const Eigen::VectorXd& nonlinearEffectsFromKinematics(const Model& model, Data& data, ConstVectorRef v) {
  inverseDynamics<true, false, true>(model, data, v.data(), nullptr, data.nonlinearEffects);
  return data.nonlinearEffects;
}

const Eigen::VectorXd& coriolisCentrifugal(const Model& model, Data& data, ConstVectorRef q,
                                           ConstVectorRef v) {
  forwardKinematics(model, data, q);
  inverseDynamics<true, false, false>(model, data, v.data(), nullptr, data.coriolis);
  return data.coriolis;
}

const Eigen::VectorXd& gravityForces(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  inverseDynamics<false, false, true>(model, data, nullptr, nullptr, data.gravity);
  return data.gravity;
}

}  // namespace pab::model
