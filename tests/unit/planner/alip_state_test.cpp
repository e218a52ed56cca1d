// The ALIP velocity against the angular momentum about the contact point,
// worked out for bodies whose motion is known in closed form.
#include "planner/alip_state.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace pab::planner {
namespace {

// L about p = L_G + (c - p) x m v, the definition (not expanded by hand).
Eigen::Vector3d momentumAbout(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Vector3d& v,
                              const Eigen::Vector3d& L_G, double m) {
  return L_G + (c - p).cross(m * v);
}

TEST(AlipState, ARodPivotingOnItsFootCountsItsOwnSpinToo) {
  // A uniform rod of length 2h standing on its end p, rolling about x at w.
  const double m = 20.0, h = 0.9, w = 0.3;
  const double I_G = m * (2 * h) * (2 * h) / 12.0;  // about its CoM
  const Eigen::Vector3d p(0.1, -0.2, 0.0), c = p + Eigen::Vector3d(0, 0, h);
  const Eigen::Vector3d omega(w, 0, 0), v = omega.cross(c - p), L_G = I_G * omega;
  const Eigen::Vector2d alip = alipVelocity(v, L_G, m, h);
  // The momentum about the foot, (I_G + m h^2) w, over m h, as a lateral velocity.
  const Eigen::Vector3d L_p = momentumAbout(p, c, v, L_G, m);
  EXPECT_NEAR(alip.y(), -L_p.x() / (m * h), 1e-15);
  EXPECT_NEAR(alip.y(), -w * h * (1.0 + I_G / (m * h * h)), 1e-15);  // = -(4/3) w h: more than the CoM's -w h
  EXPECT_NEAR(alip.x(), 0.0, 1e-15);
}

TEST(AlipState, EqualsTheMomentumAboutTheFootOverMhOnBothAxes) {
  // Any level CoM motion and any centroidal momentum: the horizontal momentum
  // about a foot h below the CoM, rotated by e_z x, over m h.
  const double m = 20.3, h = 0.89;
  const Eigen::Vector3d p(0.3, 0.05, 0.0), c = p + Eigen::Vector3d(-0.02, 0.04, h);
  const Eigen::Vector3d v(0.12, -0.31, 0.0), L_G(0.7, -0.4, 0.25);
  const Eigen::Vector3d L_p = momentumAbout(p, c, v, L_G, m);
  const Eigen::Vector2d alip = alipVelocity(v, L_G, m, h);
  EXPECT_NEAR(alip.x(), L_p.y() / (m * h), 1e-15);
  EXPECT_NEAR(alip.y(), -L_p.x() / (m * h), 1e-15);
}

TEST(AlipState, WithoutCentroidalMomentumItIsTheCoMVelocity) {
  const Eigen::Vector3d v(0.2, -0.1, 0.0);
  EXPECT_EQ(alipVelocity(v, Eigen::Vector3d::Zero(), 20.0, 0.89), v.head<2>());
}

}  // namespace
}  // namespace pab::planner
