#pragma once
// Model: the rigid-body tree of a floating-base robot, built once from a URDF
// (see urdf_loader.hpp) and never changed by the algorithms.
//
// Conventions (the one place they are defined for the whole project):
//   q = [p (3), quat w x y z (4), joint positions (nj)],        nq = 7 + nj
//   v = [v_world (3), omega_world (3), joint rates (nj)],        nv = 6 + nj
// p is the base (root link) origin in the world, v_world the velocity of that
// origin in world coordinates, omega_world the base angular velocity in world
// coordinates. Joint j has position q[7 + j] and rate v[6 + j]. The quaternion
// maps base coordinates to world; algorithms normalise it before use.
// Generalised forces are dual to v: the base rows are the world force and the
// world moment about the base origin. Jacobians are world-aligned: rows
// [linear velocity of the point in world; angular velocity in world].
// Integration of q with v is in configuration.hpp.
//
// Bodies: body 0 is the base; body b >= 1 is moved by movable joint b - 1, so
// bodies, joints and velocity indices share one order, parent before child.
// Fixed joints are merged: their child links add their inertia to the body
// they are welded to and stay available as frames (one frame per URDF link).

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/spatial.hpp"

namespace pab::model {

enum class JointType { Revolute, Continuous, Prismatic };

const char* toString(JointType type);

struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  int parentBody = 0;        // body this joint hangs from
  int body = 1;              // body it moves (= joint index + 1)
  int qIndex = 7;            // index in q
  int vIndex = 6;            // index in v
  // Joint frame in the parent body's frame at zero joint position (URDF
  // <origin>, composed with any fixed joints between the parent body and here).
  Placement placementInParent;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint (= child body) frame
  double lowerLimit = 0.0;   // rad or m; -inf/+inf for continuous joints
  double upperLimit = 0.0;
  double effortLimit = 0.0;  // N m or N (URDF <limit effort>)
  double velocityLimit = 0.0;  // rad/s or m/s
  double damping = 0.0;      // URDF <dynamics damping>, N m s/rad or N s/m
  double friction = 0.0;     // URDF <dynamics friction>, N m or N
  double rotorInertia = 0.0; // kg m^2 (or kg), reflected rotor inertia on vIndex
};

struct Body {
  std::string name;              // the URDF link that defines the body frame
  int parent = -1;               // -1 for the base
  int joint = -1;                // movable joint index, -1 for the base
  SpatialInertia inertia;        // in the body frame, merged links included
  std::vector<int> children;     // body indices
};

// A named frame rigidly attached to a body: every URDF link (its link frame).
struct Frame {
  std::string name;
  int body = 0;
  Placement placementInBody;
  bool isBodyFrame = false;       // the link frame that defines the body itself
};

struct ModelOptions {
  // Movable joints that take the first joint indices, in this order. Each
  // joint's parent must be the base or an earlier entry; joints not listed
  // follow depth-first. Empty: depth-first in urdfdom's child order.
  std::vector<std::string> jointOrder;
  // Reflected rotor inertia per joint name, kg m^2 (kg for prismatic joints).
  std::map<std::string, double> rotorInertia;
  // Gravity in the world, m/s^2 (z up).
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

struct Model {
  std::string name;              // URDF robot name
  std::string sourceFile;        // where it was loaded from
  int nq = 7;
  int nv = 6;
  int nj = 0;                    // movable joints
  std::vector<Body> bodies;      // bodies[0] is the base
  std::vector<Joint> joints;     // joints[j].body == j + 1
  std::vector<Frame> frames;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  double mass = 0.0;             // total, kg

  std::optional<int> findJoint(std::string_view jointName) const;
  std::optional<int> findFrame(std::string_view frameName) const;
  std::optional<int> findBody(std::string_view linkName) const;
  // As find*, but throw std::out_of_range naming the missing entry.
  int jointIndex(std::string_view jointName) const;
  int frameIndex(std::string_view frameName) const;
  int bodyIndex(std::string_view linkName) const;
  // Index of joint `jointName` in v (6 + joint index).
  int velocityIndex(std::string_view jointName) const { return 6 + jointIndex(jointName); }
  int configurationIndex(std::string_view jointName) const { return 7 + jointIndex(jointName); }
};

// Total mass, kg.
inline double totalMass(const Model& model) { return model.mass; }

}  // namespace pab::model
