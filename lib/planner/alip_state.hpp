#pragma once
// The ALIP state (Gong and Grizzle, "angular momentum about the contact
// point"): the footstep planner's velocity taken from the whole robot's
// angular momentum about the stance foot instead of its CoM velocity. With
// the CoM h above the foot and moving level, that momentum over m h reads as
// a velocity
//   v_alip = v_G - e_z x L_G / (m h),
// L_G being the angular momentum about the CoM. Its rate is the gravity
// moment over m h, g / h (c - p), exactly, whatever the limbs do; the CoM
// velocity's is that only when L_G stays constant (the LIP's assumption).
// Used by controller.planner_state: alip, an ablation of the paper's
// base-as-CoM state (Sec. V-A).

#include <Eigen/Core>

namespace pab::planner {

// [m/s] world x-y. com_velocity [m/s], centroidal_angular_momentum [N m s]
// (world frame), mass [kg] > 0, height [m] > 0 (the planner's LIP height).
inline Eigen::Vector2d alipVelocity(const Eigen::Vector3d& com_velocity,
                                    const Eigen::Vector3d& centroidal_angular_momentum, double mass,
                                    double height) {
  const Eigen::Vector3d& L = centroidal_angular_momentum;
  return com_velocity.head<2>() + Eigen::Vector2d(L.y(), -L.x()) / (mass * height);
}

}  // namespace pab::planner
