// PAB's dynamics against MuJoCo on 1000 random states, for Mercury and for a
// random 30-joint tree: mass matrix, b + g, g, frame and point Jacobians,
// Jdot v, centre of mass, its Jacobian and the angular momentum about it.
#include <gtest/gtest.h>

#include <random>

#include "model/dynamics.hpp"
#include "support/mujoco_reference.hpp"
#include "support/random_state.hpp"
#include "support/random_urdf.hpp"

namespace pab::model {
namespace {

constexpr int kStates = 1000;
// The issue asks for 1e-7; with principal axes handed to MuJoCo exactly (see
// mujoco_reference.cpp) the two agree to about 1e-12, so hold them to 1e-9.
constexpr double kTolerance = 1e-9;

struct Case {
  std::string name;
  std::string urdf;
  ModelOptions options;
  std::vector<std::string> frames;  // compared frames (links)
};

Case mercury() {
  Case c{"mercury", test::readFile(PAB_SOURCE_DIR "/robots/mercury/mercury.urdf"), {}, {}};
  c.options.jointOrder = {"r_abduction", "r_hip", "r_knee", "l_abduction", "l_hip", "l_knee"};
  // Test values (kg m^2), distinct per joint so a misplaced entry shows.
  double rotor = 0.01;
  for (const auto& joint : c.options.jointOrder) c.options.rotorInertia[joint] = (rotor += 0.01);
  c.frames = {"r_foot", "l_foot", "imu", "body", "r_thigh", "l_led4", "body_led1"};
  return c;
}

Case randomTree() {
  Case c{"random_tree", test::randomTreeUrdf({30, 6, 7}), {}, {}};
  for (int k = 0; k <= 36; ++k) c.frames.push_back("link" + std::to_string(k));
  c.options.rotorInertia = {{"joint3", 0.02}, {"joint10", 0.5}};
  return c;
}

class MujocoComparison : public ::testing::TestWithParam<Case (*)()> {};

TEST_P(MujocoComparison, AgreesOnRandomStates) {
  const Case c = GetParam()();
  const Model model = buildModel(c.urdf, "<" + c.name + ">", c.options);
  Data data(model);
  test::MujocoReference reference(model, c.urdf);
  std::mt19937 rng(42);

  double massError = 0, biasError = 0, gravityError = 0, jacobianError = 0, jdotError = 0,
         comError = 0, comJacobianError = 0, positionError = 0, momentumError = 0;
  Eigen::MatrixXd J6(6, model.nv), J3(3, model.nv);
  const Eigen::Vector3d offset(0.03, -0.02, 0.05);
  for (int k = 0; k < kStates; ++k) {
    const test::RandomState s = test::randomState(model, rng);
    reference.setState(s.q, s.v);

    const Eigen::MatrixXd A = crba(model, data, s.q);
    const Eigen::MatrixXd Aref = reference.massMatrix();
    massError = std::max(massError, (A - Aref).cwiseAbs().maxCoeff() / Aref.cwiseAbs().maxCoeff());
    biasError = std::max(biasError,
                         (nonlinearEffects(model, data, s.q, s.v) - reference.biasForces()).cwiseAbs().maxCoeff());
    gravityError = std::max(gravityError,
                            (gravityForces(model, data, s.q) - reference.gravityForces()).cwiseAbs().maxCoeff());

    forwardKinematics(model, data, s.q, s.v);
    for (const std::string& link : c.frames) {
      const int f = model.frameIndex(link);
      positionError = std::max(positionError, (framePosition(data, f) - reference.framePosition(link)).cwiseAbs().maxCoeff());
      frameJacobian(model, data, f, J6);
      jacobianError = std::max(jacobianError, (J6 - reference.frameJacobian(link)).cwiseAbs().maxCoeff());
      pointJacobian(model, data, f, offset, J3);
      jacobianError = std::max(jacobianError, (J3 - reference.pointJacobian(link, offset)).cwiseAbs().maxCoeff());
      jdotError = std::max(jdotError, (frameJdotV(model, data, f) - reference.frameJdotV(link)).cwiseAbs().maxCoeff());
    }
    comError = std::max(comError, (centerOfMass(model, data, s.q) - reference.com()).cwiseAbs().maxCoeff());
    comJacobianError = std::max(comJacobianError,
                                (comJacobian(model, data, s.q) - reference.comJacobian()).cwiseAbs().maxCoeff());
    momentumError = std::max(momentumError, (centroidalAngularMomentum(model, data, s.q, s.v) -
                                             reference.centroidalAngularMomentum()).cwiseAbs().maxCoeff());
  }
  RecordProperty("mass_matrix_relative", std::to_string(massError));
  std::printf("%s over %d states: mass %.2e (relative), b+g %.2e, g %.2e, position %.2e, "
              "Jacobians %.2e, JdotV %.2e, CoM %.2e, CoM Jacobian %.2e, centroidal momentum %.2e\n",
              c.name.c_str(), kStates, massError, biasError, gravityError, positionError,
              jacobianError, jdotError, comError, comJacobianError, momentumError);
  EXPECT_LE(massError, kTolerance);
  EXPECT_LE(biasError, kTolerance);
  EXPECT_LE(gravityError, kTolerance);
  EXPECT_LE(positionError, kTolerance);
  EXPECT_LE(jacobianError, kTolerance);
  EXPECT_LE(jdotError, kTolerance);
  EXPECT_LE(comError, kTolerance);
  EXPECT_LE(comJacobianError, kTolerance);
  EXPECT_LE(momentumError, kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Models, MujocoComparison, ::testing::Values(&mercury, &randomTree),
                         [](const auto& info) { return info.index == 0 ? "Mercury" : "RandomTree30"; });

// The conversion itself: MuJoCo's own kinetic energy must equal PAB's
// 0.5 v^T A v when qvel comes from toMujoco (checks T, not just T^T M T).
TEST(MujocoReference, VelocityConversionPreservesKineticEnergy) {
  const Case c = mercury();
  const Model model = buildModel(c.urdf, "<mercury>", c.options);
  Data data(model);
  test::MujocoReference reference(model, c.urdf);
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    const test::RandomState s = test::randomState(model, rng);
    reference.setState(s.q, s.v);
    mj_crb(reference.mujocoModel(), reference.mujocoData());
    Eigen::VectorXd Mv(model.nv);
    mj_mulM(reference.mujocoModel(), reference.mujocoData(), Mv.data(), reference.mujocoData()->qvel);
    const double mujocoEnergy =
        0.5 * Eigen::Map<const Eigen::VectorXd>(reference.mujocoData()->qvel, model.nv).dot(Mv);
    const double pabEnergy = 0.5 * s.v.dot(crba(model, data, s.q) * s.v);
    EXPECT_NEAR(pabEnergy, mujocoEnergy, 1e-9 * std::max(1.0, mujocoEnergy));
    Eigen::VectorXd q, v;
    reference.fromMujoco(reference.mujocoData()->qpos, reference.mujocoData()->qvel, q, v);
    EXPECT_LE((q - s.q).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE((v - s.v).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace pab::model
