#pragma once
// The two models every model test runs on: Mercury (with rotor inertias set,
// so their handling is exercised) and a random 30-joint tree.

#include <string>

#include "model/urdf_loader.hpp"
#include "support/random_urdf.hpp"

namespace pab::model::testing {

inline Model mercuryModel() {
  ModelOptions options;
  options.jointOrder = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
  double rotor = 0.01;  // kg m^2, test values distinct per joint
  for (const auto& joint : options.jointOrder) options.rotorInertia[joint] = (rotor += 0.01);
  return loadUrdf(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf", options);
}

inline Model randomTreeModel() {
  ModelOptions options;
  options.rotorInertia = {{"joint3", 0.02}, {"joint10", 0.5}};
  return buildModel(test::randomTreeUrdf({30, 6, 7}), "<random_tree>", options);
}

}  // namespace pab::model::testing
