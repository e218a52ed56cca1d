#pragma once
// Foot-ground contact (internal to lib/sim): the URDF's collision boxes against
// the plane z = 0, or against a terrain (sim/terrain_contact.hpp) when
// SimParams::terrain is set; soft contacts with Coulomb friction, a box lying
// on a face as one patch contact (ContactParams::sole), the force each foot
// receives (from ODE joint feedback) and its contact switch.
//
// The boxes are collided with the plane directly (dCollide), without a space:
// there is nothing else to collide, and it skips the broad phase. Contact
// joints and their feedback records live in buffers sized at construction.

#include <Eigen/Core>
#include <ode/ode.h>
#include <string>
#include <vector>

#include "sim/ode_robot.hpp"
#include "terrain/height_grid.hpp"

namespace pab::sim {

class GroundContact {
 public:
  // `foot_order` puts those feet first (each must own a foot box).
  // `terrain` (may be null: the flat floor) must outlive this object.
  GroundContact(const OdeRobot& robot, const ContactParams& params, double time_step,
                const std::vector<std::string>& foot_order, const terrain::HeightGrid* terrain = nullptr);
  ~GroundContact();
  GroundContact(const GroundContact&) = delete;
  GroundContact& operator=(const GroundContact&) = delete;

  // Creates this step's contact joints; call before the world step.
  void collide();
  // Reads the contact forces of the step just taken and updates the switches;
  // removes the contact joints.
  void collect();

  int footCount() const { return static_cast<int>(foot_links_.size()); }
  const std::vector<std::string>& footLinks() const { return foot_links_; }
  const Eigen::Matrix3Xd& footForces() const { return foot_force_; }  // N, world, on each foot
  const Eigen::Vector3d& otherForce() const { return other_force_; }  // N, world, on non-foot boxes
  bool switchClosed(int foot) const { return switch_closed_[foot] != 0; }
  // Contacts in this step's LCP: a box lying on a face counts 1 with ContactParams::Sole::Patch.
  int activePoints() const { return active_; }

  // ODE's soft-contact parameters for the spring-damper of ContactParams.
  static double contactErp(const ContactParams& params, double time_step);
  static double contactCfm(const ContactParams& params, double time_step);

 private:
  // Turns the four contacts of a box lying on its face across box axis
  // `thickness` into one patch, in corners[0].
  void makePatch(dGeomID box, int thickness, dContact* corners) const;

  dWorldID world_;
  ContactParams params_;
  dGeomID plane_ = nullptr;
  const terrain::HeightGrid* terrain_ = nullptr;
  std::vector<dGeomID> boxes_;
  std::vector<int> box_foot_;           // box -> foot index, -1 for a non-foot box
  std::vector<std::string> foot_links_;
  dJointGroupID group_ = nullptr;
  std::vector<dContact> contacts_;      // max_points_per_geom per box
  std::vector<dJointFeedback> feedback_;
  std::vector<int> contact_foot_;       // active contact -> foot
  int active_ = 0;
  dSurfaceParameters surface_{};        // a corner's
  dSurfaceParameters patch_surface_{};  // a patch's (ContactParams::sole)
  Eigen::Matrix3Xd foot_force_;
  Eigen::Vector3d other_force_ = Eigen::Vector3d::Zero();
  std::vector<char> switch_closed_;
};

}  // namespace pab::sim
