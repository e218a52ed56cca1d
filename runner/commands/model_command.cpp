// `pab model FILE.urdf|ROBOT`: what PAB's dynamics model makes of a URDF — bodies
// (links after merging fixed joints), movable joints, named frames, sizes,
// total mass and the CoM in the neutral configuration.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "model/dynamics.hpp"
#include "model/urdf_loader.hpp"
#include "robot_config.hpp"

namespace {

std::string vector3(Eigen::Vector3d x) {
  x = x.unaryExpr([](double c) { return std::abs(c) < 1e-12 ? 0.0 : c; });  // no "-6.8e-19"
  std::ostringstream out;
  out << std::setprecision(6) << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return out.str();
}

std::string limit(double value) {
  if (std::isinf(value)) return value < 0 ? "-inf" : "inf";
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

std::string describe(const pab::model::Model& model) {
  using namespace pab::model;
  Data data(model);
  const Eigen::VectorXd q0 = neutralConfiguration(model);
  const Eigen::Vector3d com = centerOfMass(model, data, q0);

  std::ostringstream out;
  out << std::setprecision(6);
  out << "model " << model.name << " (" << model.sourceFile << ")\n"
      << "  nq " << model.nq << ", nv " << model.nv << " (6 floating base + " << model.nj
      << " joints; q = [p, quat wxyz, joints], v = [v_world, omega_world, joint rates])\n"
      << "  total mass " << model.mass << " kg\n"
      << "  CoM at q0 (base at the origin, joints at zero) " << vector3(com) << " m\n";
  // Height above the lowest frame (the feet, for a legged robot) at q0.
  int lowest = 0;
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    if (framePosition(data, f).z() < framePosition(data, lowest).z()) lowest = f;
  }
  out << "  CoM height at q0 " << com.z() - framePosition(data, lowest).z() << " m above the lowest frame ("
      << model.frames[static_cast<std::size_t>(lowest)].name << ")\n";

  out << "bodies (" << model.bodies.size() << "; fixed-joint links merged into their parent):\n";
  for (const Body& body : model.bodies) {
    out << "  " << body.name << ": mass " << body.inertia.mass << " kg, CoM " << vector3(body.inertia.com())
        << " m, parent " << (body.parent < 0 ? std::string("(floating base)") : model.bodies[static_cast<std::size_t>(body.parent)].name)
        << "\n";
  }
  out << "joints (" << model.nj << ", in velocity order v[6 + j]):\n";
  for (const Joint& joint : model.joints) {
    const bool prismatic = joint.type == JointType::Prismatic;
    out << "  " << joint.vIndex - 6 << " " << joint.name << ": " << toString(joint.type) << ", axis "
        << vector3(joint.axis) << ", " << model.bodies[static_cast<std::size_t>(joint.parentBody)].name
        << " -> " << model.bodies[static_cast<std::size_t>(joint.body)].name << ", limits ["
        << limit(joint.lowerLimit) << ", " << limit(joint.upperLimit) << "] " << (prismatic ? "m" : "rad")
        << ", effort " << joint.effortLimit << (prismatic ? " N" : " N m") << ", velocity "
        << joint.velocityLimit << (prismatic ? " m/s" : " rad/s");
    if (joint.rotorInertia > 0) out << ", rotor inertia " << joint.rotorInertia << " kg m^2";
    out << "\n";
  }
  out << "frames (" << model.frames.size() << ", one per link):\n";
  for (const Frame& frame : model.frames) {
    out << "  " << frame.name << ": on " << model.bodies[static_cast<std::size_t>(frame.body)].name
        << " at " << vector3(frame.placementInBody.translation) << " m, world at q0 "
        << vector3(framePosition(data, model.frameIndex(frame.name))) << " m\n";
  }
  return out.str();
}

// A URDF file, or the URDF of a robot (an embedded name such as `mercury`, or
// a robot file): so `pab model mercury` works from any directory.
pab::model::Model loadModel(const std::string& argument) {
  const bool urdf_file = argument.ends_with(".urdf") || argument.ends_with(".xml");
  if (urdf_file || (std::filesystem::is_regular_file(argument) && !pab::runner::isRobotPath(argument)))
    return pab::model::loadUrdf(argument);
  const pab::runner::LoadedRobot robot = pab::runner::loadRobot(argument, {"model", 0, 0});
  return pab::model::buildModel(robot.urdf_text, robot.urdf_label);
}

void addModelCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("model", "Load a URDF (or a robot's) into PAB's dynamics model and describe it");
  auto file = std::make_shared<std::string>();
  cmd->add_option("file", *file, "URDF file, or a robot: an embedded name (pab list) or a robot file")->required();
  cmd->callback([file] {
    // Describe fully before printing, so a bad file writes nothing to stdout.
    const std::string text = describe(loadModel(*file));
    std::cout << text;
  });
}

pab::cli::CommandRegistration model_registration{"model", 10, &addModelCommand};

}  // namespace
