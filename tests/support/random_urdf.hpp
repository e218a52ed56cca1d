#pragma once
// A random kinematic tree written as URDF text, for testing dynamics against
// references on something less regular than a robot: random attachment
// points, joint frames (rpy), axes, joint types (revolute, continuous,
// prismatic, fixed), masses, centres of mass and full inertia tensors.

#include <string>

namespace pab::test {

struct RandomTreeOptions {
  int movableJoints = 30;
  int fixedJoints = 6;    // half of the fixed children carry mass, half are bare frames
  unsigned seed = 1;
};

std::string randomTreeUrdf(const RandomTreeOptions& options);

}  // namespace pab::test
