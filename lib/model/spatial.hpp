#pragma once
// Spatial algebra on fixed-size Eigen types. Every 6-vector is [linear; angular]
// (Pinocchio's order, matching the rows of the world-aligned Jacobians).
//
// Motion m = [v; w]: velocity of the point at the frame origin, angular velocity.
// Force  f = [f; n]: force, moment about the frame origin.
// All algorithms express these in world coordinates about the world origin, so
// quantities of different bodies add without transforms (Featherstone, RBDA
// section 2.13; Pinocchio's "world" variants of CRBA/RNEA).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pab::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Rigid transform: a point x in the child frame is R x + p in the parent frame.
struct Placement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Placement operator*(const Placement& child) const {
    return {rotation * child.rotation, rotation * child.translation + translation};
  }
  Eigen::Vector3d act(const Eigen::Vector3d& point) const { return rotation * point + translation; }
};

inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// v x m for two motions (the derivative of m carried by a frame moving with v).
inline Vector6d crossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  out.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return out;
}

// v x* f for a motion and a force.
inline Vector6d crossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.tail<3>().cross(f.head<3>());
  out.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return out;
}

// Rigid-body inertia about a frame origin, in the linear form (mass, first
// moment h = m c, rotational inertia about the origin) so composites are sums.
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();     // kg m
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();      // kg m^2, about the origin

  // From mass, centre of mass c and inertia about the centre of mass, all in
  // the frame this inertia is expressed in.
  static SpatialInertia fromMassCom(double mass, const Eigen::Vector3d& com,
                                    const Eigen::Matrix3d& inertiaAboutCom) {
    const Eigen::Matrix3d cx = skew(com);
    return {mass, mass * com, inertiaAboutCom - mass * cx * cx};
  }

  Eigen::Vector3d com() const {
    return mass > 0.0 ? Eigen::Vector3d(firstMoment / mass) : Eigen::Vector3d::Zero();
  }

  // Momentum of the body moving with spatial velocity m = [v; w].
  Vector6d operator*(const Vector6d& m) const {
    Vector6d f;
    f.head<3>() = mass * m.head<3>() - firstMoment.cross(m.tail<3>());
    f.tail<3>() = firstMoment.cross(m.head<3>()) + rotational * m.tail<3>();
    return f;
  }

  SpatialInertia& operator+=(const SpatialInertia& other) {
    mass += other.mass;
    firstMoment += other.firstMoment;
    rotational += other.rotational;
    return *this;
  }

  // The same inertia expressed in the parent frame of `X` (X maps this frame
  // into the parent).
  SpatialInertia transformedBy(const Placement& X) const {
    const Eigen::Vector3d h = X.rotation * firstMoment;
    const Eigen::Matrix3d px = skew(X.translation);
    const Eigen::Matrix3d hx = skew(h);
    SpatialInertia out;
    out.mass = mass;
    out.firstMoment = h + mass * X.translation;
    out.rotational = X.rotation * rotational * X.rotation.transpose() - hx * px - px * hx -
                     mass * px * px;
    return out;
  }
};

}  // namespace pab::model
