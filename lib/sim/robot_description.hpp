#pragma once
// The simulated robot as rigid bodies, read from the same URDF the controller
// uses. Links joined by fixed joints are merged into one body (combined mass,
// CoM, inertia); every link stays reachable as a frame. Named fixed joints can
// instead become passive ankles. Pure data: no ODE here.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/sim_params.hpp"

namespace pab::sim {

// One rigid body. Its frame is the frame of its root link; ODE puts the body's
// origin at the CoM, so `com` is the offset to carry between the two.
struct BodySpec {
  std::string name;                 // root link name
  int parent_joint = -1;            // index into RobotDescription::joints; -1 for the base
  double mass = 0.0;                // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       // m, in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // kg m^2, about the CoM, body axes
  Eigen::Isometry3d pose_at_zero = Eigen::Isometry3d::Identity();  // in the base frame, q = 0
};

enum class JointKind { Revolute, PassiveAnkle };

struct JointSpec {
  std::string name;
  JointKind kind = JointKind::Revolute;
  int parent_body = -1;
  int child_body = -1;
  // Joint frame in the parent body frame; equals the child body frame at q = 0.
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, joint frame (revolute)
  double lower = -1e9, upper = 1e9;  // rad (revolute; continuous: unbounded)
  double effort = 0.0;               // N m (URDF limit)
  double damping = 0.0;              // N m s/rad (URDF <dynamics>)
};

struct FrameSpec {
  std::string name;  // URDF link name
  int body = -1;
  Eigen::Isometry3d body_to_frame = Eigen::Isometry3d::Identity();
};

struct CollisionBoxSpec {
  std::string link;
  int body = -1;
  Eigen::Isometry3d body_to_box = Eigen::Isometry3d::Identity();  // box centre and axes
  Eigen::Vector3d size = Eigen::Vector3d::Zero();                 // m, full edge lengths
  bool is_foot = true;  // URDF <collision>: a foot with a contact switch; extra boxes: not
};

struct RobotDescription {
  std::string robot_name;
  std::vector<BodySpec> bodies;  // parents before children; bodies[0] is the base
  std::vector<JointSpec> joints;
  std::vector<FrameSpec> frames;
  std::vector<CollisionBoxSpec> boxes;

  int findFrame(const std::string& name) const;  // -1 when absent
  int findJoint(const std::string& name) const;  // -1 when absent
  double totalMass() const;
  // Adds sim.contact.extra_boxes (not feet). Throws std::invalid_argument for an unknown link.
  void addExtraBoxes(const std::vector<ContactParams::ExtraBox>& boxes);
};

// Reads the URDF at `urdf_path`. `ankles` says which fixed joints become
// passive ankles (Passive mode) or stay welded; in Damped mode its joints must
// be revolute, and stay Revolute here (the Simulator drops their drive).
// `mismatch` shifts CoMs and scales masses per link before merging. Throws
// pab::InputError for a missing or malformed file, unsupported joint or
// geometry types, or unknown link names.
RobotDescription loadRobotDescription(const std::string& urdf_path, const AnkleParams& ankles,
                                      const ModelMismatch& mismatch);

// The same from URDF text; `source_name` names it in errors.
RobotDescription parseRobotDescription(const std::string& urdf_xml, const std::string& source_name,
                                       const AnkleParams& ankles, const ModelMismatch& mismatch);

}  // namespace pab::sim
